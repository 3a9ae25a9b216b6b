// Pressure correction of the face-momentum form: the face flux carries eps d(u)/dt,
// the implicit drag of the particles on the face velocity (dragKf, dragKUpf from the
// staggered particle weights) and -eps grad(p)/rho + eps g; cell U from the fluxes.
{
    const surfaceScalarField alphaf0("alphaf0", fvc::interpolate(alpha.oldTime()));

    surfaceScalarField rAUf
    (
        "rAUf",
        1.0/(alphaf0/runTime.deltaT() + fvc::interpolate(UEqn.A()) + dragKf/rho)
    );
    surfaceScalarField Dp("Dp", alphaf*rAUf/rho);

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        rAUf
       *(
            alphaf0*phi.oldTime()/runTime.deltaT()
          + fvc::flux(UEqn.H())
          + dragKUpf*mesh.magSf()/rho
          + alphaf*(g & mesh.Sf())
        )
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
            U = fvc::reconstruct(phi);
            U.correctBoundaryConditions();
        }
    }
}
