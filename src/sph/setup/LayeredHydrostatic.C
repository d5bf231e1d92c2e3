#include "setup/LayeredHydrostatic.H"

#include "core/FinaliseParameters.H"

#include <cmath>

namespace scour::sph
{

namespace
{

Parameters<double> finalised(const Parameters<double>& p)
{
    Parameters<double> f = p;
    finaliseParameters(f);
    return f;
}

double gravityMagnitude(const Parameters<double>& p)
{
    return std::sqrt(p.gravity.x * p.gravity.x + p.gravity.y * p.gravity.y +
                     p.gravity.z * p.gravity.z);
}

double totalPressure(double z, const HydrostaticLayers& layers, const Parameters<double>& f)
{
    const double g = gravityMagnitude(f);
    const double rhoSed = f.phase[layers.sedimentPhase].rho0;
    const double bedDepth = layers.bedTop > z ? layers.bedTop - z : 0.0;
    if (layers.dry)
    {
        return rhoSed * g * bedDepth;
    }
    const double rhoWater = f.phase[f.liquidPhase].rho0;
    const double top = z > layers.bedTop ? z : layers.bedTop;
    const double waterDepth = layers.waterSurface > top ? layers.waterSurface - top : 0.0;
    return rhoWater * g * waterDepth + rhoSed * g * bedDepth;
}

} // namespace

double layeredTotalPressure(double z, const HydrostaticLayers& layers, const Parameters<double>& p)
{
    return totalPressure(z, layers, finalised(p));
}

double layeredDensity(double z, int phase, const HydrostaticLayers& layers,
                      const Parameters<double>& p)
{
    const Parameters<double> f = finalised(p);
    const PhaseParameters<double>& ph = f.phase[phase];
    return ph.rho0 * std::pow(1.0 + totalPressure(z, layers, f) / ph.B, 1.0 / ph.gamma);
}

double layeredPorePressure(double z, const HydrostaticLayers& layers, const Parameters<double>& p)
{
    if (layers.dry || z >= layers.waterSurface)
    {
        return 0.0;
    }
    const Parameters<double> f = finalised(p);
    return f.phase[f.liquidPhase].rho0 * gravityMagnitude(f) * (layers.waterSurface - z);
}

} // namespace scour::sph
