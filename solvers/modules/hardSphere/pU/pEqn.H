// Pressure correction for eps-weighted continuity (eq. 2.41) with -eps grad(p)/rho.
{
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + alphaf*rAUf*fvc::ddtCorr(U, phi)
    );

    // As DPMFoam: the body forces after adjustPhi, which balances the boundary fluxes of
    // the velocity alone; with eps g in them the wall faces of a closed column carry
    // alphaf rAUf g.Sf, unequal at the floor and the lid when eps differs there, and
    // adjustPhi stops with "Continuity error cannot be removed by adjusting the outflow"
    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    phiHbyA += phiForces;

    // The half cell by an inflow patch (fixed U, fixedFluxPressure p, not a wall): its
    // boundary face takes the flux of the adjacent cell's own momentum balance (that cell's
    // HbyA and rAU), so that constrainPressure's gradient there carries the drag of the
    // particles of that half cell. With U's boundary value instead the gradient is the
    // gas's weight alone, the half cell's pressure drop is lost, and the first cell's
    // reconstructed pressure gradient and velocity come out at about half (a frozen bed:
    // 0.40 m/s superficial at the first cells' centres with 0.50 m/s through them).
    forAll(phiHbyA.boundaryField(), patchi)
    {
        const fvPatch& pp = mesh.boundary()[patchi];
        if
        (
            isA<wallFvPatch>(pp) || !U.boundaryField()[patchi].fixesValue()
         || !isA<fixedFluxPressureFvPatchScalarField>(p.boundaryField()[patchi])
        )
        {
            continue;
        }
        phiHbyA.boundaryFieldRef()[patchi] =
            (HbyA.boundaryField()[patchi].patchInternalField() & pp.Sf())
          + phiForces.boundaryField()[patchi];
    }

    constrainPressure(p, U, phiHbyA, Dp);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(alphaf*Dp, p)
         ==
            fvc::ddt(alpha) + fvc::div(alphaf*phiHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/alphaf;
            alphaPhi = alphaf*phi;
            p.relax();
            // Note: across a dense/dilute interface (rAUf interpolated) this cell
            // velocity can be well below the one the fluxes carry (README, pressure
            // balance); it is kept because it is the velocity the gas's own implicit
            // drag acts on, so that the exchange with the particles is exact.
            U = HbyA + rAU*fvc::reconstruct((phiForces - pEqn.flux()/alphaf)/rAUf);
            U.correctBoundaryConditions();
        }
    }
}
