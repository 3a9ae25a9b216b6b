// Pressure correction for eps-weighted continuity (eq. 2.41) with -eps grad(p)/rho.
{
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + alphaf*rAUf*fvc::ddtCorr(U, phi) + phiForces
    );

    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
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
            // Cell velocity from the superficial fluxes that satisfy continuity, as
            // twoPhaseEulerFoam's faceMomentum does: HbyA + rAU*reconstruct(...) with
            // rAUf interpolated across a dense/dilute interface gives the dense cell
            // about half its gas velocity, and its particles half their drag.
            U = fvc::reconstruct(alphaPhi)/alpha;
            U.correctBoundaryConditions();
        }
    }
}
