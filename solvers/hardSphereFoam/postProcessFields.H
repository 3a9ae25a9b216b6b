// hardSphereFoam -postProcess: the fields a written time holds, for the function objects (no particle step, no output touched).
// Every volume and surface field the time directory has (U, p, alpha, phi, alphaPhi, Theta,
// Us, solidsFraction, the means, ...), read as written; nothing is computed, so a function
// object sees what the run wrote. postProcess.H includes this once per selected time.
IOobjectList objects(mesh, runTime.timeName());
PtrList<volScalarField> postScalars;
PtrList<volVectorField> postVectors;
PtrList<volSymmTensorField> postSymmTensors;
PtrList<surfaceScalarField> postFluxes;
for (const word& name : objects.sortedNames(volScalarField::typeName))
    postScalars.append(new volScalarField(*objects.findObject(name), mesh));
for (const word& name : objects.sortedNames(volVectorField::typeName))
    postVectors.append(new volVectorField(*objects.findObject(name), mesh));
for (const word& name : objects.sortedNames(volSymmTensorField::typeName))
    postSymmTensors.append(new volSymmTensorField(*objects.findObject(name), mesh));
for (const word& name : objects.sortedNames(surfaceScalarField::typeName))
    postFluxes.append(new surfaceScalarField(*objects.findObject(name), mesh));
