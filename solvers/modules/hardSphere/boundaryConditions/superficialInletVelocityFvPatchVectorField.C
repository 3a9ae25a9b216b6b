// superficialInletVelocity: reading its Function1, the interstitial velocity from it and the void fraction by the patch.
#include "superficialInletVelocityFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "uniformDimensionedFields.H"
#include "volFields.H"

namespace Foam
{

superficialInletVelocityFvPatchVectorField::superficialInletVelocityFvPatchVectorField
(
    const fvPatch& p, const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(p, iF)
{}


superficialInletVelocityFvPatchVectorField::superficialInletVelocityFvPatchVectorField
(
    const fvPatch& p, const DimensionedField<vector, volMesh>& iF, const dictionary& dict
)
:
    fixedValueFvPatchVectorField(p, iF, dict),
    uMfMultiple_(dict.found("uMfMultiple")),
    fixedEps_(dict.getOrDefault<scalar>("fixedVoidFraction", -1)),
    alphaName_(dict.getOrDefault<word>("alpha", "alpha"))
{
    if (dict.found("superficialVelocity") == uMfMultiple_)
    {
        FatalIOErrorInFunction(dict)
            << "superficialInletVelocity on patch " << p.name() << " needs one of superficialVelocity (m/s)"
            << " and uMfMultiple (times u_mf), each a Function1 of time" << exit(FatalIOError);
    }
    if (fixedEps_ != -1 && !(fixedEps_ > 0 && fixedEps_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "fixedVoidFraction " << fixedEps_ << " on patch " << p.name() << " must lie in (0, 1]"
            << exit(FatalIOError);
    }
    superficial_ = Function1<scalar>::New(uMfMultiple_ ? "uMfMultiple" : "superficialVelocity", dict);
}


superficialInletVelocityFvPatchVectorField::superficialInletVelocityFvPatchVectorField
(
    const superficialInletVelocityFvPatchVectorField& ptf, const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF, const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchVectorField(ptf, p, iF, mapper),
    superficial_(ptf.superficial_.clone()),
    uMfMultiple_(ptf.uMfMultiple_),
    fixedEps_(ptf.fixedEps_),
    alphaName_(ptf.alphaName_)
{}


superficialInletVelocityFvPatchVectorField::superficialInletVelocityFvPatchVectorField
(
    const superficialInletVelocityFvPatchVectorField& ptf
)
:
    fixedValueFvPatchVectorField(ptf),
    superficial_(ptf.superficial_.clone()),
    uMfMultiple_(ptf.uMfMultiple_),
    fixedEps_(ptf.fixedEps_),
    alphaName_(ptf.alphaName_)
{}


superficialInletVelocityFvPatchVectorField::superficialInletVelocityFvPatchVectorField
(
    const superficialInletVelocityFvPatchVectorField& ptf, const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(ptf, iF),
    superficial_(ptf.superficial_.clone()),
    uMfMultiple_(ptf.uMfMultiple_),
    fixedEps_(ptf.fixedEps_),
    alphaName_(ptf.alphaName_)
{}


scalar superficialInletVelocityFvPatchVectorField::superficial(scalar t) const
{
    if (!uMfMultiple_) return superficial_->value(t);
    if (!db().foundObject<uniformDimensionedScalarField>("uMf"))
    {
        FatalErrorInFunction
            << "superficialInletVelocity on patch " << patch().name() << " gives uMfMultiple, but no u_mf is"
            << " known: the hardSphere module (foamRun, hardSphereFoam) computes it; with another solver give"
            << " superficialVelocity in m/s" << exit(FatalError);
    }
    // as the coupling's own inflows: u_mf times the multiple
    return db().lookupObject<uniformDimensionedScalarField>("uMf").value()*superficial_->value(t);
}


void superficialInletVelocityFvPatchVectorField::updateCoeffs()
{
    if (updated()) return;
    const scalar us = superficial(db().time().value());
    const vectorField n(patch().nf());
    vectorField& Up = *this;
    if (fixedEps_ > 0)
    {
        forAll(Up, i) Up[i] = -n[i]*us/fixedEps_;
    }
    else
    {
        const scalarField eps
        (
            patch().lookupPatchField<volScalarField, scalar>(alphaName_).patchInternalField()
        );
        forAll(Up, i) Up[i] = -n[i]*us/eps[i];
    }
    fixedValueFvPatchVectorField::updateCoeffs();
}


void superficialInletVelocityFvPatchVectorField::write(Ostream& os) const
{
    fvPatchField<vector>::write(os);
    superficial_->writeData(os);
    if (fixedEps_ > 0) os.writeEntry("fixedVoidFraction", fixedEps_);
    os.writeEntryIfDifferent<word>("alpha", "alpha", alphaName_);
    writeEntry("value", os);
}


makePatchTypeField(fvPatchVectorField, superficialInletVelocityFvPatchVectorField);

} // End namespace Foam
