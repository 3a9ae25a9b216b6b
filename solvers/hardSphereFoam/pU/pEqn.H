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
            // Note: across a dense/dilute interface (rAUf interpolated) this cell
            // velocity can be well below the one the fluxes carry (README, pressure
            // balance); it is kept because it is the velocity the gas's own implicit
            // drag acts on, so that the exchange with the particles is exact.
            U = HbyA + rAU*fvc::reconstruct((phiForces - pEqn.flux()/alphaf)/rAUf);
            U.correctBoundaryConditions();
        }
    }
}
