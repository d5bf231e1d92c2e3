#include "Decomposition.H"

#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

#include <algorithm>
#include <sstream>

namespace scour::parallel
{

namespace fs = std::filesystem;

namespace
{

// The slab index along one axis: the k with bounds[k] <= c < bounds[k + 1].
int slabOf(const std::vector<int>& bounds, int c)
{
    const auto it = std::upper_bound(bounds.begin() + 1, bounds.end() - 1, c);
    return int(it - (bounds.begin() + 1));
}

} // namespace

DecompositionSettings readDecomposeParDict(const fs::path& caseDir, const sphCase::CaseAxes& axes)
{
    const Dictionary d = Dictionary::read(caseDir / "system" / "decomposeParDict");
    DecompositionSettings s;
    s.subdomains = d.getCheck<int>(
        "numberOfSubdomains", [](int v) { return v >= 1; }, ">= 1");
    const std::string method = d.get<std::string>("method");
    if (method == "simple")
    {
        s.method = DecompositionMethod::Simple;
    }
    else if (method == "hierarchical")
    {
        s.method = DecompositionMethod::Hierarchical;
    }
    else
    {
        d.failAt("method",
                 "unknown decomposition method " + method + " (ScourSPH: simple, hierarchical)");
    }
    // OpenFOAM v1912 reads <method>Coeffs, or the generic coeffs.
    const Dictionary* coeffs = d.findDict(method + "Coeffs");
    if (coeffs == nullptr)
    {
        coeffs = d.findDict("coeffs");
    }
    if (coeffs == nullptr)
    {
        d.failAt(method + "Coeffs",
                 "neither " + method + "Coeffs nor coeffs with n (nx ny nz) is defined");
    }
    const std::array<int, 3> n = coeffs->get<std::array<int, 3>>("n");
    long product = 1;
    for (int a = 0; a < 3; ++a)
    {
        if (n[std::size_t(a)] < 1)
        {
            coeffs->failAt("n", "every entry of n must be >= 1");
        }
        product *= n[std::size_t(a)];
    }
    if (product != s.subdomains)
    {
        coeffs->failAt("n", "n (" + std::to_string(n[0]) + " " + std::to_string(n[1]) + " " +
                                std::to_string(n[2]) + ") makes " + std::to_string(product) +
                                " subdomains, numberOfSubdomains is " +
                                std::to_string(s.subdomains));
    }
    if (axes.dimension() == 2)
    {
        const int normal = axes.normalAxis();
        if (n[std::size_t(normal)] != 1)
        {
            coeffs->failAt("n", std::string("a 2-D case cannot be split along ") + "xyz"[normal] +
                                    ", the axis normal to its plane: n must be 1 there");
        }
        // The engine's x and z are the case's in-plane axes (CaseAxes): map n through the same
        // mapping as a vector (its components are positive: the mapping only permutes).
        const sph::Vec3<double> e = axes.vectorToEngine({double(n[0]), double(n[1]), double(n[2])});
        s.n = {int(e.x + 0.5), 1, int(e.z + 0.5)};
    }
    else
    {
        s.n = n;
    }
    return s;
}

Decomposition::Decomposition(const DecompositionSettings& settings, const std::array<int, 3>& cells,
                             const std::vector<std::array<int, 3>>& cellOfParticle,
                             const std::array<int, 3>& periodic, int haloCells)
    : n_(settings.n), cells_(cells), halo_(haloCells)
{
    for (std::size_t a = 0; a < 3; ++a)
    {
        if (n_[a] > cells_[a])
        {
            throw FatalError("decomposeParDict: " + std::to_string(n_[a]) + " subdomains along " +
                             "xyz"[a] + " (engine axes) but the cell grid has only " +
                             std::to_string(cells_[a]) + " cells of the neighbour search there");
        }
        if (n_[a] > 1 && periodic[a] != 0)
        {
            throw FatalError(std::string("decomposeParDict: the periodic axis ") + "xyz"[a] +
                             " (engine axes) cannot be split (split another axis)");
        }
        std::vector<int>& b = bounds_[a];
        b.assign(std::size_t(n_[a]) + 1, 0);
        b[std::size_t(n_[a])] = cells_[a];
        if (settings.method == DecompositionMethod::Simple || n_[a] == 1)
        {
            for (int k = 1; k < n_[a]; ++k)
            {
                b[std::size_t(k)] = int((long(k) * cells_[a] + n_[a] / 2) / n_[a]);
            }
        }
        else
        {
            // Equal particle counts: the cumulative histogram along the axis cut at k N / n.
            std::vector<long> hist(std::size_t(cells_[a]), 0);
            for (const std::array<int, 3>& c : cellOfParticle)
            {
                ++hist[std::size_t(c[a])];
            }
            const long total = long(cellOfParticle.size());
            long sum = 0;
            int k = 1;
            for (int c = 0; c < cells_[a] && k < n_[a]; ++c)
            {
                sum += hist[std::size_t(c)];
                while (k < n_[a] && sum * n_[a] >= long(k) * total)
                {
                    b[std::size_t(k)] = c + 1;
                    ++k;
                }
            }
            // At least one cell per slab.
            for (int j = 1; j < n_[a]; ++j)
            {
                b[std::size_t(j)] = std::max(b[std::size_t(j)], b[std::size_t(j - 1)] + 1);
            }
            for (int j = n_[a] - 1; j >= 1; --j)
            {
                b[std::size_t(j)] = std::min(b[std::size_t(j)], b[std::size_t(j + 1)] - 1);
            }
        }
    }
}

int Decomposition::ownerOf(const std::array<int, 3>& cell) const
{
    const int i = slabOf(bounds_[0], cell[0]);
    const int j = slabOf(bounds_[1], cell[1]);
    const int k = slabOf(bounds_[2], cell[2]);
    return i + n_[0] * (j + n_[1] * k);
}

int Decomposition::distance(int rank, const std::array<int, 3>& cell) const
{
    const int slab[3] = {rank % n_[0], (rank / n_[0]) % n_[1], rank / (n_[0] * n_[1])};
    int d = 0;
    for (std::size_t a = 0; a < 3; ++a)
    {
        const int lo = bounds_[a][std::size_t(slab[a])];
        const int hi = bounds_[a][std::size_t(slab[a]) + 1]; // exclusive
        const int da = cell[a] < lo ? lo - cell[a] : (cell[a] >= hi ? cell[a] - hi + 1 : 0);
        d = std::max(d, da);
    }
    return d;
}

bool Decomposition::rebalance(const std::vector<double>& rankSeconds, double tolerance)
{
    bool moved = false;
    for (std::size_t a = 0; a < 3; ++a)
    {
        if (n_[a] == 1)
        {
            continue;
        }
        std::vector<double> load(std::size_t(n_[a]), 0.0);
        for (int r = 0; r < subdomains(); ++r)
        {
            const int slab[3] = {r % n_[0], (r / n_[0]) % n_[1], r / (n_[0] * n_[1])};
            load[std::size_t(slab[a])] += rankSeconds[std::size_t(r)];
        }
        std::vector<int>& b = bounds_[a];
        for (std::size_t k = 1; k < std::size_t(n_[a]); ++k)
        {
            const int widthBelow = b[k] - b[k - 1];
            const int widthAbove = b[k + 1] - b[k];
            if (load[k - 1] > (1 + tolerance) * load[k] && widthBelow > 1)
            {
                --b[k];
                moved = true;
            }
            else if (load[k] > (1 + tolerance) * load[k - 1] && widthAbove > 1)
            {
                ++b[k];
                moved = true;
            }
        }
    }
    return moved;
}

std::vector<int> Decomposition::serialize() const
{
    std::vector<int> out{n_[0], n_[1], n_[2], cells_[0], cells_[1], cells_[2], halo_};
    for (const std::vector<int>& b : bounds_)
    {
        out.insert(out.end(), b.begin(), b.end());
    }
    return out;
}

Decomposition Decomposition::deserialize(const std::vector<int>& data)
{
    Decomposition d;
    d.n_ = {data[0], data[1], data[2]};
    d.cells_ = {data[3], data[4], data[5]};
    d.halo_ = data[6];
    std::size_t at = 7;
    for (std::size_t a = 0; a < 3; ++a)
    {
        const std::size_t m = std::size_t(d.n_[a]) + 1;
        d.bounds_[a].assign(data.begin() + long(at), data.begin() + long(at + m));
        at += m;
    }
    return d;
}

std::string Decomposition::describe() const
{
    std::ostringstream os;
    os << n_[0] << " x " << n_[1] << " x " << n_[2] << " boxes of cells (engine axes);";
    for (std::size_t a = 0; a < 3; ++a)
    {
        if (n_[a] == 1)
        {
            continue;
        }
        os << ' ' << "xyz"[a] << " cells";
        for (std::size_t k = 0; k + 1 < bounds_[a].size(); ++k)
        {
            os << " [" << bounds_[a][k] << ' ' << bounds_[a][k + 1] << ')';
        }
        os << ';';
    }
    os << " halo " << halo_ << " cells";
    return os.str();
}

} // namespace scour::parallel
