#pragma once
// A small liquid-sediment set-up shared by the restart test (tests/sph) and the multiphase cloud
// output tests (tests/solver).

#include "SphTestCases.H"

#include <cmath>

namespace scour::sph::test
{

// A water layer over a saturated sand bed in a 2-D tank (SEDIMENT_API.md): phase 0 water, phase 1
// sediment (porosity 0.42, quartz grains, 30 degrees friction, HBP rheology, Darcy seepage, Vand
// suspension), the hydrostatic pore pressure (its Jacobi sweep carries the pore pressure from step
// to step) and the lagged stress 2 mu D'.
inline Case waterOverBed()
{
    Case c;
    Parameters<double>& p = c.params;
    const double W = 0.1, H = 0.1, bed = 0.04, dp = 0.005;
    p.dimension = 2;
    p.dp = dp;
    p.coefh = 1.5;
    p.viscosity = ViscosityModel::Artificial;
    p.alpha = 0.1;
    p.diffusion = DensityDiffusionModel::Fourtakas;
    p.boundary = BoundaryModel::Dbc;
    p.numPhases = 2;
    p.phase[0].kind = PhaseKind::Liquid;
    p.phase[0].rho0 = 1000;
    p.phase[0].c0 = 10 * std::sqrt(9.81 * H);
    p.phase[0].nu = 1e-6;
    PhaseParameters<double>& s = p.phase[1];
    s.kind = PhaseKind::Sediment;
    s.porosity = 0.42;
    s.grainDensity = 2650;
    s.rho0 = 0.42 * 1000 + 0.58 * 2650; // what finaliseParameters derives; set for the set-up
    s.c0 = p.phase[0].c0;
    s.frictionAngle = 30 * std::acos(-1.0) / 180;
    s.cohesion = 0;
    s.rheology = RheologyModel::HerschelBulkleyPapanastasiou;
    s.consistency = 0.1;
    s.powerIndex = 1;
    s.papanastasiouM = 100;
    s.muMax = 10;
    s.permeability = 1e-3;
    s.suspension = SuspensionModel::Vand;
    s.cvMax = 0.3;
    p.rho0 = 1000;
    p.c0 = p.phase[0].c0;
    const int layers = 3;
    const double margin = (layers + 1) * dp;
    p.domainMin = {-margin, 0, -margin};
    p.domainMax = {W + margin, 0, 2 * H};
    fillBox(c.particles, {0, 0, 0}, {W, 0, bed}, dp, 2, s.rho0, fluidCode(1));
    fillBox(c.particles, {0, 0, bed}, {W, 0, H}, dp, 2, 1000, fluidCode(0));
    addTankWalls(c.particles, {0, 0, 0}, {W, 0, 1.5 * H}, dp, layers, 2, 1000, kindFixedBoundary);
    setMassesFromDensity(c.particles, 0, c.particles.size(), dp, 2);
    return c;
}

} // namespace scour::sph::test
