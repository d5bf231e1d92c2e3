#include "DerivedNumbers.H"

#include "core/CellGridView.H"
#include "core/ParticleView.H"
#include "neighbours/CellGrid.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace scour::sphCase
{

DerivedNumbers derivedNumbers(const sph::Parameters<double>& p, bool doublePrecision)
{
    DerivedNumbers d;
    d.h = p.h;
    d.support = p.support;
    d.c0 = p.c0;
    d.B = p.B;
    const double g = std::sqrt(p.gravity.x * p.gravity.x + p.gravity.y * p.gravity.y +
                               p.gravity.z * p.gravity.z);
    const double dtf = g > 0 ? std::sqrt(p.h / g) : 1e30;
    double dt = p.cfl * std::min(dtf, p.h / p.c0);
    if (p.viscosity != sph::ViscosityModel::Artificial && p.nu > 0)
    {
        dt = std::min(dt, 0.125 * p.h * p.h / p.nu);
    }
    d.dtEstimate = p.dtFixed > 0 ? p.dtFixed : std::max(dt, p.dtMin);
    const sph::CellGridView<double> grid = sph::makeCellGrid(p);
    d.cells = static_cast<long long>(grid.numCells);

    // The arrays of core/ParticleView.H: persistent ones twice (the sort permutes into a second
    // buffer), per-step ones once, plus the sort's key and index.
    const std::size_t r = doublePrecision ? sizeof(double) : sizeof(float);
    const bool sps = p.viscosity == sph::ViscosityModel::LaminarSps;
    const std::size_t persistent = sizeof(sph::Vec3<double>) * 2 // pos, pos0
                                   + 4 * r * 3                   // relPosMass, velRho, velRho0
                                   + 3 * r                       // ghostOffset
                                   + (sps ? 6 * r : 0)           // stress
                                   + 4 + 4 + 4;                  // type, id, exclusion
    const std::size_t perStep = 4                                // cellKey
                                + 4 * r * 2                      // accDrho, shiftDivr
                                + r                              // viscDt
                                + (sps ? 6 * r : 0)              // strain
                                + 8;                             // sort key and index
    d.bytesPerParticle = 2 * persistent + perStep;
    return d;
}

std::string describe(const DerivedNumbers& d, std::size_t particles)
{
    std::ostringstream os;
    os << "    smoothing length h = " << d.h << " m, kernel support 2h = " << d.support << " m\n"
       << "    speed of sound c0 = " << d.c0 << " m/s, Tait B = " << d.B << " Pa\n"
       << "    time step at rest ~ " << d.dtEstimate << " s\n"
       << "    neighbour grid: " << d.cells << " cells\n"
       << "    engine memory ~ " << d.bytesPerParticle << " bytes/particle, "
       << double(d.bytesPerParticle) * double(particles) / 1048576.0 << " MiB for " << particles
       << " particles\n";
    return os.str();
}

} // namespace scour::sphCase
