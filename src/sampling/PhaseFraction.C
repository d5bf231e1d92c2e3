#include "PhaseFraction.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scour::sampling
{

double referenceKernelSum(const SamplingKernel& kernel)
{
    const int d = kernel.dimension();
    const double dp = kernel.dp();
    const double vol = d == 2 ? dp * dp : dp * dp * dp;
    const int reach = int(std::ceil(kernel.support() / dp)) + 1;
    // Offsets of the evaluation point in units of dp: node, edge midpoint, face centre, centre.
    const double offsets[4][3] = {{0, 0, 0}, {0.5, 0, 0}, {0.5, 0.5, 0}, {0.5, 0.5, 0.5}};
    const int nOffsets = d == 2 ? 3 : 4;
    double smallest = std::numeric_limits<double>::max();
    for (int o = 0; o < nOffsets; ++o)
    {
        double sum = 0;
        const int kz0 = d == 2 ? 0 : -reach, kz1 = d == 2 ? 0 : reach;
        for (int i = -reach; i <= reach; ++i)
        {
            for (int j = -reach; j <= reach; ++j)
            {
                for (int k = kz0; k <= kz1; ++k)
                {
                    const double dx = (i - offsets[o][0]) * dp, dy = (j - offsets[o][1]) * dp,
                                 dz = d == 2 ? 0 : (k - offsets[o][2]) * dp;
                    sum += vol * kernel.value(std::sqrt(dx * dx + dy * dy + dz * dz));
                }
            }
        }
        smallest = std::min(smallest, sum);
    }
    return smallest;
}

double phaseFraction(double phaseSum, double fluidSum, double boundarySum, double reference)
{
    if (boundarySum >= 0.5 * reference)
    {
        return 0;
    }
    const double den = std::max(fluidSum, reference - boundarySum);
    if (!(den > 0))
    {
        return 0;
    }
    return std::clamp(phaseSum / den, 0.0, 1.0);
}

} // namespace scour::sampling
