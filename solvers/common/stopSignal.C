// The stop request of SIGTERM/SIGINT: a flag set by the handler, read by the time loop.
#include "stopSignal.H"

#include <csignal>

namespace
{

volatile std::sig_atomic_t received_ = 0;

extern "C" void onStopSignal(int sig)
{
    if (received_ != 0)
    {
        std::signal(sig, SIG_DFL);      // the second signal: end now (async-signal-safe)
        std::raise(sig);
        return;
    }
    received_ = sig;
}

} // End anonymous namespace


void Foam::stopSignal::install()
{
    struct sigaction sa{};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGTERM, &sa, nullptr);
    sigaction(SIGINT, &sa, nullptr);
}


int Foam::stopSignal::received()
{
    return received_;
}


const char* Foam::stopSignal::name(int signal)
{
    return signal == SIGTERM ? "SIGTERM" : signal == SIGINT ? "SIGINT" : "a signal";
}
