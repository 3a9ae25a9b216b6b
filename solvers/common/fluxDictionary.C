// Reading particleFlux of constant/dpmProperties: particle drains and feeds on the faces of the box.
#include "dpmDictionary.H"
#include "Switch.H"
#include "SubField.H"

namespace Foam
{

namespace
{

//- xMin ... zMax -> (axis, high side); a fatal IO error listing the faces otherwise.
std::pair<int, bool> readFace(const dictionary& rule, int dimension)
{
    const word face = rule.get<word>("face");
    const wordList faces({"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"});
    for (int k = 0; k < 2*dimension; ++k)
    {
        if (face == faces[k]) return {k/2, k % 2 == 1};
    }
    FatalIOErrorInFunction(rule)
        << "face " << face << " in " << rule.name() << " is not a face of the " << dimension
        << "-D box; valid faces: " << wordList(faces.begin(), faces.begin() + 2*dimension) << exit(FatalIOError);
    return {0, false};
}

//- The face of the mesh's bounding box a patch lies on (every face of it normal to one axis, at
//  the box's bound); a fatal IO error naming the patches, or saying where the patch lies, otherwise.
std::pair<int, bool> patchFace(const dictionary& rule, const polyMesh& mesh, int dimension)
{
    const word name = rule.get<word>("patch");
    const label patchi = mesh.boundaryMesh().findPatchID(name);
    if (patchi < 0)
    {
        FatalIOErrorInFunction(rule)
            << "patch " << name << " in " << rule.name() << " is not a patch of the mesh; its patches: "
            << mesh.boundaryMesh().names() << exit(FatalIOError);
    }
    const polyPatch& pp = mesh.boundaryMesh()[patchi];
    const boundBox& box = mesh.bounds();
    const scalar tol = 1e-9*mag(box.span());
    for (int axis = 0; axis < dimension && pp.size(); ++axis)
    {
        for (const bool hi : {false, true})
        {
            const scalar bound = hi ? box.max()[axis] : box.min()[axis];
            bool on = true;
            forAll(pp, facei)
            {
                const vector n = pp.faceNormals()[facei];
                on = on && mag(pp.faceCentres()[facei][axis] - bound) <= tol && mag(mag(n[axis]) - 1) <= 1e-9;
            }
            if (on) return {axis, hi};
        }
    }
    FatalIOErrorInFunction(rule)
        << "patch " << name << " in " << rule.name() << " does not lie on one face of the mesh's box "
        << box << " (particle feeds and drains act on the box's faces: give the face, xMin ... "
        << (dimension == 3 ? "zMax" : "yMax") << ", or a patch that covers part of one)" << exit(FatalIOError);
    return {0, false};
}

} // End anonymous namespace


void dpmDictionary::readParticleFlux(const dictionary& dict, dpm::Settings& s, const polyMesh* mesh)
{
    s.fluxInterval = dict.getOrDefault<scalar>("interval", 0);
    if (!(s.fluxInterval >= 0 && s.fluxInterval < GREAT))
    {
        FatalIOErrorInFunction(dict)
            << "interval " << s.fluxInterval << " in " << dict.name() << " must be >= 0 (s between the"
            << " exchanges; 0: every 10 time steps)" << exit(FatalIOError);
    }
    for (const entry& e : dict)
    {
        if (!e.isDict()) continue;
        const dictionary& rule = e.dict();
        dpm::FluxRuleSettings r;
        r.name = e.keyword();
        const word type = rule.get<word>("type");
        if (type != "feed" && type != "drain")
        {
            FatalIOErrorInFunction(rule)
                << "type " << type << " in " << rule.name() << ": valid types are feed (particles arrive"
                << " through the face) and drain (particles leave through it)" << exit(FatalIOError);
        }
        r.feed = type == "feed";
        checkKeywords(rule, r.feed ? wordList({"type", "face", "patch", "zone", "species", "massFlux", "recycle", "maxOwed", "velocity", "depth", "seed"})
                                   : wordList({"type", "face", "patch", "zone"}));
        if (rule.found("patch") == rule.found("face"))
        {
            FatalIOErrorInFunction(rule)
                << rule.name() << " needs one of face (xMin ... zMax) and patch (hardSphereFoam: a patch on one"
                << " face of the box)" << exit(FatalIOError);
        }
        if (rule.found("patch") && !mesh)
        {
            FatalIOErrorInFunction(rule)
                << "patch in " << rule.name() << ": dpmRun has no mesh; give the face of the box (xMin ... zMax)"
                << exit(FatalIOError);
        }
        std::tie(r.axis, r.hi) = rule.found("patch") ? patchFace(rule, *mesh, s.domain.dimension)
                                                     : readFace(rule, s.domain.dimension);
        r.zone = rule.getOrDefault<scalar>("zone", r.feed ? 3 : 2);
        if (r.feed)
        {
            const word species = rule.getOrDefault<word>("species", word(s.species.front().name));
            r.species = -1;
            for (std::size_t k = 0; k < s.species.size(); ++k) if (s.species[k].name == species) r.species = label(k);
            if (r.species < 0)
            {
                FatalIOErrorInFunction(rule)
                    << "species " << species << " in " << rule.name() << " is not one of the case's (species in "
                    << "constant/dpmProperties)" << exit(FatalIOError);
            }
            if (rule.found("massFlux") == rule.found("recycle"))
            {
                FatalIOErrorInFunction(rule)
                    << rule.name() << " needs one of massFlux (kg/(m2 s)) and recycle (the name of a drain whose"
                    << " particles it feeds back)" << exit(FatalIOError);
            }
            r.recycle = rule.getOrDefault<word>("recycle", word::null);
            r.maxOwed = rule.getOrDefault<scalar>("maxOwed", r.maxOwed);
            r.massFlux = rule.getOrDefault<scalar>("massFlux", 0);
            const vector v = rule.getOrDefault<vector>("velocity", Zero);
            r.velocity = {v.x(), v.y(), v.z()};
            r.depth = rule.getOrDefault<scalar>("depth", 0);
            r.seed = static_cast<std::uint64_t>(rule.getOrDefault<label>("seed", 1));
        }
        s.fluxRules.push_back(r);
    }
}

} // End namespace Foam
