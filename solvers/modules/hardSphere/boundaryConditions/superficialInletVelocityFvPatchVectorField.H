// The inlet in 0/U by its superficial velocity: U = -n u_s(t)/eps, u_s a Function1 of time in m/s or in multiples of u_mf.
#ifndef superficialInletVelocityFvPatchVectorField_H
#define superficialInletVelocityFvPatchVectorField_H

#include "fixedValueFvPatchFields.H"
#include "Function1.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
Class
    Foam::superficialInletVelocityFvPatchVectorField

Description
    The distributor (or a jet) of a fluidized bed as a boundary condition of the
    interstitial gas velocity: U = -n u_s(t)/eps on the patch, with u_s the
    superficial velocity (a Function1 of time) and eps the void fraction of the
    cells next to the patch (or a fixed one). For DPMFoam users this is
    interstitialInletVelocity (U = inletVelocity/alpha) with the superficial
    velocity given as a Function1 of time, or as multiples of the minimum
    fluidization velocity that the hardSphere module computes (Ergun force
    balance at coupling.minimumFluidizationVoidFraction).

Usage
    inlet
    {
        type                superficialInletVelocity;
        uMfMultiple         3;      // or superficialVelocity 0.9; (either a Function1)
        fixedVoidFraction   0.4;    // optional: eps of the thesis's inlet cells
        alpha               alpha;  // optional: the void fraction field
        value               uniform (0 0 0);
    }

    with `inlet { patch inlet; }` in constant/dpmProperties' coupling. uMfMultiple
    needs the hardSphere module (it registers u_mf as the object uMf); other
    solvers can use superficialVelocity.

\*---------------------------------------------------------------------------*/

class superficialInletVelocityFvPatchVectorField
:
    public fixedValueFvPatchVectorField
{
    //- The superficial velocity (m/s) or its multiple of u_mf
    autoPtr<Function1<scalar>> superficial_;
    bool uMfMultiple_ = false;
    //- The inlet cells' void fraction, -1: the cells next to the patch
    scalar fixedEps_ = -1;
    word alphaName_ = "alpha";

public:
    TypeName("superficialInletVelocity");

    superficialInletVelocityFvPatchVectorField(const fvPatch&, const DimensionedField<vector, volMesh>&);
    superficialInletVelocityFvPatchVectorField
    (
        const fvPatch&, const DimensionedField<vector, volMesh>&, const dictionary&
    );
    superficialInletVelocityFvPatchVectorField
    (
        const superficialInletVelocityFvPatchVectorField&, const fvPatch&,
        const DimensionedField<vector, volMesh>&, const fvPatchFieldMapper&
    );
    superficialInletVelocityFvPatchVectorField(const superficialInletVelocityFvPatchVectorField&);
    superficialInletVelocityFvPatchVectorField
    (
        const superficialInletVelocityFvPatchVectorField&, const DimensionedField<vector, volMesh>&
    );

    virtual tmp<fvPatchVectorField> clone() const
    {
        return tmp<fvPatchVectorField>(new superficialInletVelocityFvPatchVectorField(*this));
    }
    virtual tmp<fvPatchVectorField> clone(const DimensionedField<vector, volMesh>& iF) const
    {
        return tmp<fvPatchVectorField>(new superficialInletVelocityFvPatchVectorField(*this, iF));
    }

    //- The superficial velocity at time t (m/s): the Function1 times u_mf for uMfMultiple.
    scalar superficial(scalar t) const;
    const Function1<scalar>& function() const { return superficial_(); }
    bool uMfMultiple() const { return uMfMultiple_; }
    scalar fixedVoidFraction() const { return fixedEps_; }

    virtual void updateCoeffs();
    virtual void write(Ostream&) const;
};

} // End namespace Foam

#endif
