// Pressure correction of the face-momentum form: the face flux carries eps d(u)/dt,
// the implicit drag of the particles on the face velocity (dragKf, dragKUpf from the
// staggered particle weights) and -eps grad(p)/rho + eps g; cell U from the fluxes.
// With densityModel idealGas the continuity is d(eps rho)/dt + div(eps rho u) = 0 with
// rho = psi (p0 + p) (low-Mach form of the momentum equation, rho lagged in it).
{
    const surfaceScalarField alphaf0("alphaf0", fvc::interpolate(alpha.oldTime()));
    const surfaceScalarField rhof("rhof", fvc::interpolate(rhoGas));

    surfaceScalarField rAUf
    (
        "rAUf",
        1.0/(alphaf0/runTime.deltaT() + fvc::interpolate(UEqn.A()) + dragKf/rhof)
    );
    surfaceScalarField Dp("Dp", alphaf*rAUf/rhof);

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        rAUf
       *(
            alphaf0*phi.oldTime()/runTime.deltaT()
          + fvc::flux(UEqn.H())
          + dragKUpf*mesh.magSf()/rhof
          + alphaf*(g & mesh.Sf())
        )
    );

    // A closed box: as the cell form (and DPMFoam), adjustPhi balances the boundary fluxes of
    // the velocity alone and the body forces come after it; with eps g in them the floor and
    // the lid carry alphaf rAUf g.Sf, unequal where eps differs, and adjustPhi stopped with
    // "Continuity error cannot be removed by adjusting the outflow" (found by the
    // speed-accuracy study's terminalVelocity scene). With an open boundary the flux is
    // summed as before (the same rounding, the same runs).
    if (p.needReference())
    {
        phiHbyA = rAUf*(alphaf0*phi.oldTime()/runTime.deltaT() + fvc::flux(UEqn.H()));
        // and, as constrainHbyA does for the cell form, the velocity's own flux on the
        // patches that fix it (the walls: zero)
        forAll(phiHbyA.boundaryField(), patchi)
        {
            if (!U.boundaryField()[patchi].assignable())
            {
                phiHbyA.boundaryFieldRef()[patchi] = U.boundaryField()[patchi] & mesh.Sf().boundaryField()[patchi];
            }
        }
        adjustPhi(phiHbyA, U, p);
        phiHbyA += rAUf*(dragKUpf*mesh.magSf()/rhof + alphaf*(g & mesh.Sf()));
    }

    constrainPressure(p, U, phiHbyA, Dp);

    while (pimple.correctNonOrthogonal())
    {
        tmp<fvScalarMatrix> tpEqn
        (
            compressible
          ? (
                fvc::ddt(alpha, rhoGas) + psi*correction(fvm::ddt(alpha, p))
              + fvc::div(alphaf*rhof*phiHbyA)
              - fvm::laplacian(alphaf*rhof*Dp, p)
            )
          : (
                fvm::laplacian(alphaf*Dp, p)
             ==
                fvc::ddt(alpha) + fvc::div(alphaf*phiHbyA)
            )
        );
        fvScalarMatrix& pEqn = tpEqn.ref();

        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = compressible ? phiHbyA + pEqn.flux()/(alphaf*rhof) : phiHbyA - pEqn.flux()/alphaf;
            alphaPhi = alphaf*phi;
            if (compressible)
            {
                rhoGas = rho + psi*p;
                nuGas = mu/rhoGas;
            }
            p.relax();
            U = fvc::reconstruct(phi);
            U.correctBoundaryConditions();
        }
    }
}
