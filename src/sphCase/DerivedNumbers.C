#include "DerivedNumbers.H"

#include "core/CellGridView.H"
#include "core/ParticleView.H"
#include "neighbours/CellGrid.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace scour::sphCase
{

DerivedNumbers derivedNumbers(const sph::Parameters<double>& p, bool doublePrecision,
                              const std::vector<std::string>& phaseNames)
{
    DerivedNumbers d;
    d.h = p.h;
    d.support = p.support;
    d.c0 = p.c0;
    d.B = p.B;
    double cMax = p.c0;
    double dtViscous = 1e30;
    for (int k = 0; k < p.numPhases; ++k)
    {
        const sph::PhaseParameters<double>& ph = p.phase[k];
        PhaseNumbers n;
        n.name = std::size_t(k) < phaseNames.size() ? phaseNames[std::size_t(k)]
                                                    : "phase " + std::to_string(k);
        n.rho0 = ph.rho0;
        n.c0 = ph.c0;
        n.B = ph.B;
        n.sediment = ph.kind == sph::PhaseKind::Sediment;
        if (n.sediment)
        {
            n.dtViscous = 0.125 * p.h * p.h * ph.rho0 / ph.muMax;
            dtViscous = std::min(dtViscous, n.dtViscous);
        }
        cMax = std::max(cMax, ph.c0);
        d.phases.push_back(n);
    }
    const double g = std::sqrt(p.gravity.x * p.gravity.x + p.gravity.y * p.gravity.y +
                               p.gravity.z * p.gravity.z);
    const double dtf = g > 0 ? std::sqrt(p.h / g) : 1e30;
    double dt = p.cfl * std::min(dtf, p.h / cMax);
    if (p.viscosity != sph::ViscosityModel::Artificial && p.nu > 0)
    {
        dt = std::min(dt, 0.125 * p.h * p.h / p.nu);
    }
    dt = std::min(dt, dtViscous);
    d.dtEstimate = p.dtFixed > 0 ? p.dtFixed : std::max(dt, p.dtMin);
    const sph::CellGridView<double> grid = sph::makeCellGrid(p);
    d.cells = static_cast<long long>(grid.numCells);

    // The arrays of core/ParticleView.H: persistent ones twice (the sort permutes into a second
    // buffer), per-step ones once, plus the sort's key and index.  The lagged stress is kept by
    // laminarSPS and the multiphase model, which also keeps the pore pressure and writes the
    // per-step sediment state (skeleton pressure, viscosity, c_v, |gammaDot|) and yield flag.
    const std::size_t r = doublePrecision ? sizeof(double) : sizeof(float);
    const bool sps = p.viscosity == sph::ViscosityModel::LaminarSps;
    const bool multi = p.multiphase != 0;
    const bool shifting = p.shifting != sph::ShiftingModel::None;
    // Positions are cell + Real offset (core/ParticleView.H): pos0 is a Real offset.
    const std::size_t persistent = 3 * r                        // pos0
                                   + 4 * r * 3                  // relPosMass, velRho, velRho0
                                   + 3 * r                      // ghostOffset
                                   + (sps || multi ? 6 * r : 0) // stress
                                   + (multi ? r : 0)            // porePressure
                                   + 4 + 4 + 4;                 // type, id, exclusion
    const std::size_t perStep = 4                               // cellKey
                                + 4 * r * (shifting ? 2 : 1)    // accDrho, shiftDivr
                                + r                             // viscDt
                                + (sps || multi ? 6 * r : 0)    // strain
                                + (multi ? 4 * r + 1 : 0)       // sediment, yielded
                                + 8;                            // sort key and index
    d.bytesPerParticle = 2 * persistent + perStep;
    return d;
}

std::string describe(const DerivedNumbers& d, std::size_t particles)
{
    std::ostringstream os;
    os << "    smoothing length h = " << d.h << " m, kernel support 2h = " << d.support << " m\n";
    if (d.phases.size() <= 1)
    {
        os << "    speed of sound c0 = " << d.c0 << " m/s, Tait B = " << d.B << " Pa\n";
    }
    else
    {
        for (const PhaseNumbers& n : d.phases)
        {
            os << "    " << n.name << (n.sediment ? " (sediment)" : " (liquid)")
               << ": rho0 = " << n.rho0 << " kg/m^3, c0 = " << n.c0 << " m/s, Tait B = " << n.B
               << " Pa";
            if (n.sediment)
            {
                os << ", viscous time step limit 0.125 h^2 rho0/muMax = " << n.dtViscous << " s";
            }
            os << "\n";
        }
    }
    os << "    time step at rest ~ " << d.dtEstimate << " s\n"
       << "    neighbour grid: " << d.cells << " cells\n"
       << "    engine memory ~ " << d.bytesPerParticle << " bytes/particle, "
       << double(d.bytesPerParticle) * double(particles) / 1048576.0 << " MiB for " << particles
       << " particles\n";
    return os.str();
}

} // namespace scour::sphCase
