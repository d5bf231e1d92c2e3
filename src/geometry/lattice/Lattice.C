#include "lattice/Lattice.H"

#include "errors/FatalError.H"

#include <cmath>
#include <sstream>

namespace scour::geometry
{

Lattice::Lattice(const BoundBox& domain, double dp, int dimension, int normalAxis,
                 double planeCoordinate)
    : dp_(dp), dimension_(dimension), normalAxis_(dimension == 3 ? -1 : normalAxis)
{
    if (!(dp > 0) || !std::isfinite(dp))
    {
        throw FatalError("lattice spacing dp = " + std::to_string(dp) + " is not > 0");
    }
    if (dimension != 2 && dimension != 3)
    {
        throw FatalError("dimension " + std::to_string(dimension) + " is not 2 or 3");
    }
    if (dimension == 2 && (normalAxis < 0 || normalAxis > 2))
    {
        throw FatalError("a 2-D lattice needs the normal axis 0, 1 or 2");
    }
    double total = 1;
    for (int a = 0; a < 3; ++a)
    {
        if (a == normalAxis_)
        {
            origin_[a] = planeCoordinate;
            n_[a] = 1;
            continue;
        }
        const double extent = domain.max[a] - domain.min[a];
        // 1e-9 relative slack so that an extent that is a whole number of dp up to rounding
        // (0.3/0.01 = 29.999999999999996) keeps its last point.
        const double cells = std::floor(extent / dp * (1 + 1e-9));
        if (!(cells >= 1))
        {
            std::ostringstream m;
            m << "the domain " << domain.min.transpose() << " to " << domain.max.transpose()
              << " is thinner than dp = " << dp << " along " << axisName(a);
            throw FatalError(m.str());
        }
        origin_[a] = domain.min[a] + 0.5 * dp;
        n_[a] = static_cast<std::size_t>(cells);
        total *= cells;
    }
    if (total > std::ldexp(1.0, 40))
    {
        throw FatalError("the lattice at dp = " + std::to_string(dp) + " would have " +
                         std::to_string(total) + " points: dp is too small for the domain");
    }
}

Point Lattice::point(std::size_t index) const
{
    const std::array<std::size_t, 3> c = ijk(index);
    return point(c[0], c[1], c[2]);
}

std::string axisName(int axis)
{
    return axis == 0 ? "x" : axis == 1 ? "y" : "z";
}

} // namespace scour::geometry
