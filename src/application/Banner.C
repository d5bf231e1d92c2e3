#include "Banner.H"

#include "ArgList.H"

#include <ctime>
#include <ostream>
#include <unistd.h>

namespace scour
{

void printBanner(std::ostream& os, const ArgList& args, int nProcs)
{
    char host[256] = "unknown";
    gethostname(host, sizeof(host) - 1);
    const std::time_t now = std::time(nullptr);
    char date[64];
    char clock[64];
    std::strftime(date, sizeof(date), "%b %d %Y", std::localtime(&now));
    std::strftime(clock, sizeof(clock), "%H:%M:%S", std::localtime(&now));

    os << "/*---------------------------------------------------------------------------*\\\n"
          "  ScourSPH                   | SPH for violent free-surface flows over\n"
          "  smoothed particle          | erodible beds, in OpenFOAM case folders\n"
          "  hydrodynamics              | Version:  0.1.0\n"
          "\\*---------------------------------------------------------------------------*/\n";
    os << "Build  : ScourSPH-0.1.0\n";
    os << "Arch   : \"LSB;label=32;scalar=64\"\n";
    os << "Exec   : " << args.commandLine() << "\n";
    os << "Date   : " << date << "\n";
    os << "Time   : " << clock << "\n";
    os << "Host   : " << host << "\n";
    os << "PID    : " << getpid() << "\n";
    os << "Case   : " << args.casePath().string() << "\n";
    os << "nProcs : " << nProcs << "\n";
    printSeparator(os);
}

void printSeparator(std::ostream& os)
{
    os << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n";
}

} // namespace scour
