// Gas momentum, eq. 2.42 divided by the gas density: eps-weighted transport,
// Newtonian stress (3.44), drag implicit per cell; -eps grad(p) and eps g in pEqn.H.
tUEqn =
(
    fvm::ddt(alpha, U) + fvm::div(alphaPhi, U)
  - fvm::Sp(fvc::ddt(alpha) + fvc::div(alphaPhi), U)
  - fvm::laplacian(alpha*nu, U)
  - fvc::div(alpha*nu*dev2(T(fvc::grad(U))))
 ==
    dragKUp/rho
  - fvm::Sp(dragK/rho, U)
);

fvVectorMatrix& UEqn = tUEqn.ref();
UEqn.relax();

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        fvc::reconstruct(alphaf*((g & mesh.Sf()) - fvc::snGrad(p)*mesh.magSf()/rho))
    );
}
