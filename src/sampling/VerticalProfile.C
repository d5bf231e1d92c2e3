#include "VerticalProfile.H"

#include "InterfaceHeight.H"
#include "PhaseFraction.H"
#include "errors/FatalError.H"

#include <algorithm>
#include <cmath>

namespace scour::sampling
{

std::vector<VerticalProfile> sampleColumns(const ParticleSampler& sampler,
                                           const std::vector<Eigen::Vector3d>& through,
                                           const Eigen::Vector3d& up, double eMin, double eMax,
                                           double de, double reference)
{
    if (!(eMax > eMin) || !(de > 0) || std::abs(up.norm() - 1) > 1e-9 ||
        sampler.nGroups() != nPhaseGroups)
    {
        throw FatalError("vertical profile: needs eMax > eMin, de > 0, a unit vertical and a "
                         "sampler of the water, sediment and boundary groups");
    }
    const std::size_t nz = std::size_t(std::ceil((eMax - eMin) / de - 1e-9)) + 1;
    std::vector<double> elevation(nz);
    for (std::size_t k = 0; k < nz; ++k)
    {
        elevation[k] = std::min(eMin + double(k) * de, eMax);
    }
    std::vector<Eigen::Vector3d> points;
    points.reserve(through.size() * nz);
    for (const Eigen::Vector3d& p : through)
    {
        const double e0 = up.dot(p);
        for (double e : elevation)
        {
            points.push_back(p + (e - e0) * up);
        }
    }
    const Interpolation r = sampler.interpolate(points, {});
    std::vector<VerticalProfile> out(through.size());
    for (std::size_t c = 0; c < through.size(); ++c)
    {
        VerticalProfile& v = out[c];
        v.elevation = elevation;
        v.water.resize(nz);
        v.sediment.resize(nz);
        v.boundary.resize(nz);
        for (std::size_t k = 0; k < nz; ++k)
        {
            const std::size_t i = c * nz + k;
            const double sw = r.kernelSum(i, waterGroup), ss = r.kernelSum(i, sedimentGroup),
                         sb = r.kernelSum(i, boundaryGroup);
            v.water[k] = phaseFraction(sw, sw + ss, sb, reference);
            v.sediment[k] = phaseFraction(ss, sw + ss, sb, reference);
            v.boundary[k] = sb / reference;
        }
    }
    return out;
}

namespace
{

// Integral of a ds from elevation e0 up to the end of the profile (trapezoid rule, the value at
// e0 linearly interpolated).
double integralFrom(const std::vector<double>& e, const std::vector<double>& a, double e0)
{
    double sum = 0;
    for (std::size_t k = 1; k < e.size(); ++k)
    {
        double lo = e[k - 1], alo = a[k - 1];
        if (e[k] <= e0)
        {
            continue;
        }
        if (lo < e0)
        {
            alo = a[k - 1] + (a[k] - a[k - 1]) * (e0 - lo) / (e[k] - lo);
            lo = e0;
        }
        sum += 0.5 * (alo + a[k]) * (e[k] - lo);
    }
    return sum;
}

} // namespace

ColumnLevels columnLevels(const VerticalProfile& profile, HeightMethod method)
{
    const std::vector<double>& e = profile.elevation;
    std::vector<double> fluid(profile.water.size());
    std::size_t firstWet = fluid.size();
    for (std::size_t k = 0; k < fluid.size(); ++k)
    {
        fluid[k] = profile.water[k] + profile.sediment[k];
        if (fluid[k] >= 0.5 && firstWet == fluid.size())
        {
            firstWet = k;
        }
    }
    ColumnLevels l;
    if (firstWet == fluid.size())
    {
        return l;
    }
    l.wet = true;
    l.floor = *lowestCrossing(e, fluid);
    for (std::size_t k = firstWet + 1; k-- > 0;)
    {
        if (k < profile.boundary.size() && profile.boundary[k] >= 0.5)
        {
            const std::size_t j = std::min(k + 1, e.size() - 1);
            const double b0 = profile.boundary[k], b1 = profile.boundary[j];
            l.floor = j == k || b1 == b0 ? e[k] : e[k] + (0.5 - b0) / (b1 - b0) * (e[j] - e[k]);
            break;
        }
    }
    if (method == HeightMethod::crossing)
    {
        l.surface = crossingHeight(e, fluid).value_or(l.floor);
        l.bed = crossingHeight(e, profile.sediment).value_or(l.floor);
        return l;
    }
    l.bed = l.floor + integralFrom(e, profile.sediment, l.floor);
    l.surface = l.floor + integralFrom(e, fluid, l.floor);
    return l;
}

} // namespace scour::sampling
