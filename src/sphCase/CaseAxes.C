#include "CaseAxes.H"

#include "errors/FatalError.H"

namespace scour::sphCase
{

const char* planeName(Plane plane)
{
    switch (plane)
    {
    case Plane::xy:
        return "xy";
    case Plane::xz:
        return "xz";
    case Plane::yz:
        return "yz";
    }
    return "xy";
}

CaseAxes::CaseAxes(int dimension, Plane plane, double normalCoordinate)
    : dimension_(dimension), plane_(plane), normalValue_(normalCoordinate)
{
    if (dimension != 2 && dimension != 3)
    {
        throw FatalError("CaseAxes: dimension must be 2 or 3, not " + std::to_string(dimension));
    }
    if (dimension == 2)
    {
        switch (plane)
        {
        case Plane::xy:
            first_ = 0;
            second_ = 1;
            normal_ = 2;
            break;
        case Plane::xz:
            first_ = 0;
            second_ = 2;
            normal_ = 1;
            break;
        case Plane::yz:
            first_ = 1;
            second_ = 2;
            normal_ = 0;
            break;
        }
    }
}

sph::Vec3<double> CaseAxes::vectorToEngine(const std::array<double, 3>& v) const
{
    if (dimension_ == 3)
    {
        return {v[0], v[1], v[2]};
    }
    return {v[std::size_t(first_)], 0.0, v[std::size_t(second_)]};
}

sph::Vec3<double> CaseAxes::pointToEngine(const std::array<double, 3>& x) const
{
    return vectorToEngine(x);
}

std::array<double, 3> CaseAxes::vectorToCase(const sph::Vec3<double>& v) const
{
    if (dimension_ == 3)
    {
        return {v.x, v.y, v.z};
    }
    std::array<double, 3> c{0, 0, 0};
    c[std::size_t(first_)] = v.x;
    c[std::size_t(second_)] = v.z;
    return c;
}

std::array<double, 3> CaseAxes::pointToCase(const sph::Vec3<double>& x) const
{
    std::array<double, 3> c = vectorToCase(x);
    if (dimension_ == 2)
    {
        c[std::size_t(normal_)] = normalValue_;
    }
    return c;
}

} // namespace scour::sphCase
