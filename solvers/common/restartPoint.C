// Start time selection: a time directory is a restart point only when complete (gas fields, then the state file).
#include "restartPoint.H"
#include "OSspecific.H"

namespace Foam
{

const wordList& restartPoint::gasFields()
{
    static const wordList names({"U", "p", "phi", "alpha", "alphaPhi"});
    return names;
}


wordList restartPoint::startFields(const Time& runTime)
{
    wordList held;
    const instantList times = runTime.times();
    for (const instant& t : times)
    {
        if (t.name() == runTime.constant()) continue;
        const fileName first = runTime.path()/t.name();
        for (const word& f : gasFields())
        {
            if (isFile(first/f) || isFile(first/f + ".gz")) held.append(f);
        }
        break;
    }
    return held;
}


wordList restartPoint::missing(const fileName& dir, const wordList& newRunFields)
{
    const fileName state = dir/"uniform"/"dpmState.h5";
    // a directory a run wrote has uniform/time (OpenFOAM), the state or its .tmp
    const bool written = isFile(dir/"uniform"/"time") || isFile(state) || isFile(state + ".tmp");
    wordList lacks;
    // the start of a new run needs U and p; a run killed before it wrote uniform/time can
    // leave a directory that holds neither, or only some fields, and is no start either
    for (const word& f : (written ? gasFields() : newRunFields))
    {
        if (!isFile(dir/f) && !isFile(dir/f + ".gz")) lacks.append(f);
    }
    if (!written) return lacks;
    if (!isFile(state)) lacks.append(isFile(state + ".tmp") ? "uniform/dpmState.h5 (only its .tmp)" : "uniform/dpmState.h5");
    return lacks;
}


autoPtr<Time> restartPoint::createTime(const argList& args)
{
    Info<< "Create time\n" << endl;
    autoPtr<Time> runTime(new Time(Time::controlDictName, args));
    const wordList start = startFields(runTime());
    const wordList lacks = missing(runTime->timePath(), start);
    if (lacks.empty()) return runTime;

    const word startFrom = runTime->controlDict().getOrDefault<word>("startFrom", "latestTime");
    if (startFrom != "latestTime")
    {
        FatalErrorInFunction
            << "time directory " << runTime->timeName() << " of " << runTime->path() << " (startFrom " << startFrom
            << " in system/controlDict) is not a complete restart point: it lacks " << lacks
            << " (a run stopped while writing it). Restart from an earlier write time (startTime in"
            << " system/controlDict) or with startFrom latestTime, which skips incomplete times"
            << exit(FatalError);
    }
    const instantList times = runTime->times();
    instant chosen(-1, word::null);
    for (label i = times.size() - 1; i >= 0; --i)
    {
        if (times[i].name() == runTime->constant()) continue;
        const wordList l = missing(runTime->path()/times[i].name(), start);
        if (l.empty())
        {
            chosen = times[i];
            break;
        }
        WarningInFunction
            << "startFrom latestTime: skipping time directory " << times[i].name()
            << ", not a complete restart point (it lacks " << l << ")" << endl;
    }
    if (chosen.name().empty())
    {
        FatalErrorInFunction
            << "startFrom latestTime: no time directory of " << runTime->path()
            << " is a complete restart point or the start of a new run" << exit(FatalError);
    }
    Info<< "Starting from time " << chosen.name() << ", the latest complete restart point" << nl << endl;
    dictionary dict(runTime->controlDict());
    dict.set("startFrom", word("startTime"));
    dict.set("startTime", chosen.value());
    const fileName rootPath = args.rootPath(), caseName = args.caseName();
    runTime.reset(nullptr);
    runTime.reset(new Time(dict, rootPath, caseName, "system", "constant", !args.found("noFunctionObjects")));
    return runTime;
}


bool restartPoint::anythingToDo(const Time& runTime)
{
    const scalar start = runTime.value(), end = runTime.endTime().value(), dt = runTime.deltaTValue();
    const word startName = Time::timeName(start), endName = Time::timeName(end);
    if (end < start - 0.5*dt)
    {
        FatalErrorInFunction
            << "endTime " << endName << " in system/controlDict is before the start time " << startName
            << " (startFrom " << runTime.controlDict().getOrDefault<word>("startFrom", "latestTime")
            << "): set endTime > " << startName << exit(FatalError);
    }
    if (end < start + 0.5*dt)
    {
        Info<< "Nothing to do: the run starts at its endTime " << endName << " (time directory "
            << runTime.timeName() << "); raise endTime in system/controlDict to continue it."
            << " No output was touched." << nl << "End" << nl << endl;
        return false;
    }
    return true;
}

} // End namespace Foam
