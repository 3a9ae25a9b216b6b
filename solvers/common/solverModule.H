// The module interface foamRun runs (OpenFOAM.org v11's solver class, written for v1912): fixed phases of a time step, selected by name.
#ifndef solverModule_H
#define solverModule_H

#include "Time.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "typeInfo.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
Class
    Foam::solverModule

Description
    A solver as a module: the case's `solver <name>;` in system/controlDict
    names it (OpenFOAM.org's foamRun convention), runModule() drives its time
    loop in foamRun's order:

        while (runTime.run())
            preSolve; ++runTime;
            while (loop()) prePredictor, momentumPredictor, pressureCorrector, postCorrector
            postSolve; write
        end

    The phases are OpenFOAM.org's; write(), stopped() and end() are this
    project's (v1912 has no foamRun): a module writes its own restart state after
    Time's fields, makes a restart point when a signal stops it, and writes its
    summary at the end. A module that only moves particles has one pass per step
    (loop()'s default) and leaves the gas phases empty.

\*---------------------------------------------------------------------------*/

class solverModule
{
public:
    //- Runtime type information
    TypeName("solverModule");

    declareRunTimeSelectionTable
    (
        autoPtr, solverModule, time, (Time& runTime), (runTime)
    );

    //- The module of that name: one linked in or in lib<name>.so; a fatal error
    //  lists the valid names otherwise.
    static autoPtr<solverModule> New(const word& name, Time& runTime);

    //- The names of the modules that can be selected now.
    static wordList names();

    explicit solverModule(Time& runTime) : runTime_(runTime) {}
    virtual ~solverModule() = default;

    // The phases of a time step, in foamRun's order

        //- Before the time is advanced
        virtual void preSolve() {}
        //- Whether to make (another) pass of the corrector phases: one pass per
        //  step by default, PIMPLE's outer loop in the gas modules
        virtual bool loop();
        virtual void prePredictor() {}
        virtual void momentumPredictor() {}
        virtual void pressureCorrector() {}
        virtual void postCorrector() {}
        //- After the corrector loop (the particles' step in the coupled module)
        virtual void postSolve() {}

    // This project's additions

        //- The write of a step: Time's fields (runTime.write()) and what must follow them
        virtual void write() { runTime_.write(); }
        //- A signal stopped the run after this step: make the step a restart point
        //  if the module can
        virtual void stopped() {}
        //- The end of the run: signal is 0, or the signal that stopped it
        virtual void end(int signal) { (void)signal; }

protected:
    Time& runTime_;

private:
    bool passDone_ = false;
};

//- A module of type Type registered under its TypeName, for solverModule::New.
#define addSolverModule(Type)                                                  \
    defineTypeNameAndDebug(Type, 0);                                           \
    addToRunTimeSelectionTable(solverModule, Type, time)

} // End namespace Foam

#endif
