#pragma once
// Initial state of still water over a saturated sediment bed at rest (set-up for tests and
// examples): the total vertical stress of the layered column,
//   p(z) = rho_w g (z_w - max(z, z_b)) + rho_sat g max(z_b - z, 0)   (z <= z_w),
// i.e. p = rho_w g h_w + rho_sat g d at depth d into the bed (z_w the water surface, z_b the bed
// surface), each particle's density from its own phase's Tait EOS at that stress,
//   rho = rho0 (1 + p / B)^(1/gamma),
// and the pore pressure of the sediment, the water pressure continued into the bed,
// p_pw = rho_w g (z_w - z).  The skeleton pressure P_total - p_pw is then the Terzaghi effective
// stress (rho_sat - rho_w) g d = (1 - n)(rho_s - rho_w) g d.  A dry bed (pores filled with air,
// no water above) has p = rho_sed g (z_b - z) and no pore pressure.
// (The linear p(z) is the form the issue asks for; LatticeFill.H's hydrostaticDensity is the
// exact compressible profile of one liquid, the difference is of order g H / c0^2 ~ 1%.)

#include "core/Parameters.H"

namespace scour::sph
{

struct HydrostaticLayers
{
    double bedTop = 0;       // z_b
    double waterSurface = 0; // z_w >= z_b (ignored when dry)
    bool dry = false;        // no water: pores filled with air, no pore pressure
    int sedimentPhase = 1;   // the phase of the bed (its rho0 is rho_sat)
};

// Total vertical stress [Pa] at height z.  p: the parameters as the engine will get them
// (finalised here on a copy, so that a sediment rho0 derived from grainDensity is used).
double layeredTotalPressure(double z, const HydrostaticLayers& layers, const Parameters<double>& p);

// Density of a particle of `phase` at height z (walls: phase 0, whose EOS they use).
double layeredDensity(double z, int phase, const HydrostaticLayers& layers,
                      const Parameters<double>& p);

// Pore-water pressure [Pa] of a sediment particle at height z (0 when dry or above z_w).
double layeredPorePressure(double z, const HydrostaticLayers& layers, const Parameters<double>& p);

} // namespace scour::sph
