// Cell form: 1/A of the momentum equation at cells and faces, the pressure equation's
// diffusivity and the body force's flux, for PIMPLE's correctors (pU/pEqn.H).
volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));
surfaceScalarField Dp("Dp", alphaf*rAUf/rho);
surfaceScalarField phiForces("phiForces", alphaf*rAUf*(g & mesh.Sf()));
