// Face-momentum form (twoPhaseEulerFoam's faceMomentum): transport and Newtonian stress
// (3.44) of eq. 2.42 at the cells; time derivative, drag, -eps grad(p) and eps g are
// taken at the faces in pUf/pEqn.H, where the particles' drag acts on face velocities.
tUEqn =
(
    fvm::div(alphaPhi, U) - fvm::Sp(fvc::div(alphaPhi), U)
  - fvm::laplacian(alpha*nuGas, U)
  - fvc::div(alpha*nuGas*dev2(T(fvc::grad(U))))
);

fvVectorMatrix& UEqn = tUEqn.ref();
UEqn.relax();
