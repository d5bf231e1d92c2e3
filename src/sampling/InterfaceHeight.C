#include "InterfaceHeight.H"

#include "errors/FatalError.H"

#include <string>

namespace scour::sampling
{

namespace
{

void checkProfile(const std::vector<double>& s, const std::vector<double>& alpha)
{
    if (s.size() != alpha.size())
    {
        throw FatalError("interface height: " + std::to_string(s.size()) + " heights but " +
                         std::to_string(alpha.size()) + " values");
    }
    for (std::size_t k = 1; k < s.size(); ++k)
    {
        if (!(s[k] > s[k - 1]))
        {
            throw FatalError("interface height: the heights must increase (sample " +
                             std::to_string(k) + ")");
        }
    }
}

// The s where the straight line through (s0, a0), (s1, a1) takes the value "level" (a0 and a1 on
// either side of it).
double crossing(double s0, double a0, double s1, double a1, double level)
{
    return a1 == a0 ? s0 : s0 + (level - a0) / (a1 - a0) * (s1 - s0);
}

} // namespace

std::optional<double> crossingHeight(const std::vector<double>& s, const std::vector<double>& alpha,
                                     double level)
{
    checkProfile(s, alpha);
    for (std::size_t k = s.size(); k-- > 0;)
    {
        if (alpha[k] >= level)
        {
            if (k + 1 == s.size())
            {
                return s[k];
            }
            return crossing(s[k], alpha[k], s[k + 1], alpha[k + 1], level);
        }
    }
    return std::nullopt;
}

std::optional<double> lowestCrossing(const std::vector<double>& s, const std::vector<double>& alpha,
                                     double level)
{
    checkProfile(s, alpha);
    for (std::size_t k = 0; k < s.size(); ++k)
    {
        if (alpha[k] >= level)
        {
            if (k == 0)
            {
                return s[0];
            }
            return crossing(s[k - 1], alpha[k - 1], s[k], alpha[k], level);
        }
    }
    return std::nullopt;
}

double integratedHeight(const std::vector<double>& s, const std::vector<double>& alpha)
{
    checkProfile(s, alpha);
    if (s.empty())
    {
        return 0;
    }
    double h = s[0];
    for (std::size_t k = 1; k < s.size(); ++k)
    {
        h += 0.5 * (alpha[k] + alpha[k - 1]) * (s[k] - s[k - 1]);
    }
    return h;
}

} // namespace scour::sampling
