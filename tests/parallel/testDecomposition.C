// The decomposition of the cell grid (src/parallel/Decomposition.H): system/decomposeParDict in
// OpenFOAM's format and its errors, simple and hierarchical boxes, halo distances, the dynamic
// load balancing of the slab boundaries.

#include "Decomposition.H"

#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <gtest/gtest.h>

#include <unistd.h>

using namespace scour;
using namespace scour::parallel;
namespace fs = std::filesystem;

namespace
{

fs::path caseWith(const std::string& dict)
{
    const fs::path d =
        fs::temp_directory_path() / ("scourDecomposition_" + std::to_string(getpid()));
    fs::create_directories(d / "system");
    writeFileAtomically(d / "system" / "decomposeParDict",
                        "FoamFile { version 2.0; format ascii; class dictionary; object "
                        "decomposeParDict; }\n" +
                            dict);
    return d;
}

TEST(Decomposition, ReadsOpenFoamsDecomposeParDictInCaseAxes)
{
    // The interFoam damBreak tutorial's spelling (generic coeffs), in a 2-D x-y case: case y is
    // the engine's z.
    const sphCase::CaseAxes xy(2, sphCase::Plane::xy);
    DecompositionSettings s = readDecomposeParDict(
        caseWith("numberOfSubdomains 4;\nmethod simple;\ncoeffs { n (2 2 1); }\n"), xy);
    EXPECT_EQ(s.subdomains, 4);
    EXPECT_EQ(s.method, DecompositionMethod::Simple);
    EXPECT_EQ(s.n, (std::array<int, 3>{2, 1, 2}));
    // <method>Coeffs wins over coeffs, as in OpenFOAM.
    s = readDecomposeParDict(caseWith("numberOfSubdomains 3;\nmethod hierarchical;\n"
                                      "hierarchicalCoeffs { n (1 3 1); order xyz; }\n"
                                      "coeffs { n (3 1 1); }\n"),
                             xy);
    EXPECT_EQ(s.method, DecompositionMethod::Hierarchical);
    EXPECT_EQ(s.n, (std::array<int, 3>{1, 1, 3}));
    const sphCase::CaseAxes three(3, sphCase::Plane::xy);
    s = readDecomposeParDict(
        caseWith("numberOfSubdomains 6;\nmethod simple;\nsimpleCoeffs { n (1 2 3); }\n"), three);
    EXPECT_EQ(s.n, (std::array<int, 3>{1, 2, 3}));
}

TEST(Decomposition, BadDictionariesFailNamingTheKeyword)
{
    const sphCase::CaseAxes xy(2, sphCase::Plane::xy);
    const auto keywordOf = [&](const std::string& dict)
    {
        try
        {
            readDecomposeParDict(caseWith(dict), xy);
        }
        catch (const FatalIOError& e)
        {
            return e.keyword();
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(keywordOf("numberOfSubdomains 3;\nmethod simple;\ncoeffs { n (2 1 1); }\n"), "n");
    EXPECT_EQ(keywordOf("numberOfSubdomains 2;\nmethod scotch;\n"), "method");
    EXPECT_EQ(keywordOf("numberOfSubdomains 0;\nmethod simple;\ncoeffs { n (1 1 1); }\n"),
              "numberOfSubdomains");
    EXPECT_EQ(keywordOf("numberOfSubdomains 2;\nmethod simple;\n"), "simpleCoeffs");
    // 2-D x-y: z is the normal axis, it cannot be split.
    EXPECT_EQ(keywordOf("numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 1 2); }\n"), "n");
}

TEST(Decomposition, SimpleBoxesOwnersAndHaloDistances)
{
    DecompositionSettings s;
    s.subdomains = 6;
    s.n = {3, 2, 1};
    const Decomposition d(s, {10, 4, 1}, {}, {0, 0, 0}, 8);
    EXPECT_EQ(d.subdomains(), 6);
    // Equal numbers of cells: x 10 cells in 3 slabs at round(10 k / 3) = 3, 7.
    EXPECT_EQ(d.bound(0, 1), 3);
    EXPECT_EQ(d.bound(0, 2), 7);
    EXPECT_EQ(d.bound(1, 1), 2);
    // Rank i + 3 j owns box (i, j).
    EXPECT_EQ(d.ownerOf({0, 0, 0}), 0);
    EXPECT_EQ(d.ownerOf({3, 0, 0}), 1);
    EXPECT_EQ(d.ownerOf({9, 3, 0}), 5);
    // Chebyshev distance in cells to a box (0 inside): rank 0 is x [0 3), y [0 2).
    EXPECT_EQ(d.distance(0, {2, 1, 0}), 0);
    EXPECT_EQ(d.distance(0, {3, 1, 0}), 1);
    EXPECT_EQ(d.distance(0, {8, 3, 0}), 6);
    // A periodic axis cannot be split; an axis cannot have more slabs than cells.
    EXPECT_THROW(Decomposition(s, {10, 4, 1}, {}, {1, 0, 0}, 8), FatalError);
    EXPECT_THROW(Decomposition(s, {2, 4, 1}, {}, {0, 0, 0}, 8), FatalError);
}

TEST(Decomposition, HierarchicalSlabsHoldEqualParticleCounts)
{
    // 90 particles in cells 0..9 of x, all of them in the first 3 cells (30 per cell): two
    // slabs of 45 particles cut inside cell 1, at the cell boundary 2 (the first where the
    // cumulative count reaches half).
    std::vector<std::array<int, 3>> cells;
    for (int c = 0; c < 3; ++c)
    {
        for (int k = 0; k < 30; ++k)
        {
            cells.push_back({c, 0, 0});
        }
    }
    DecompositionSettings s;
    s.subdomains = 2;
    s.method = DecompositionMethod::Hierarchical;
    s.n = {2, 1, 1};
    const Decomposition d(s, {10, 1, 1}, cells, {0, 0, 0}, 8);
    EXPECT_EQ(d.bound(0, 1), 2);
    // Three slabs of the same particles: one cell each, the last slab taking the empty rest.
    s.subdomains = 3;
    s.n = {3, 1, 1};
    const Decomposition d3(s, {10, 1, 1}, cells, {0, 0, 0}, 8);
    EXPECT_EQ(d3.bound(0, 1), 1);
    EXPECT_EQ(d3.bound(0, 2), 2);
}

TEST(Decomposition, RebalanceMovesBoundariesTowardsTheSlowerSlab)
{
    DecompositionSettings s;
    s.subdomains = 3;
    s.n = {3, 1, 1};
    Decomposition d(s, {9, 1, 1}, {}, {0, 0, 0}, 8);
    ASSERT_EQ(d.bound(0, 1), 3);
    ASSERT_EQ(d.bound(0, 2), 6);
    // Rank 0 slow: the first boundary moves down one cell; ranks 1 and 2 balanced within 10%.
    EXPECT_TRUE(d.rebalance({2.0, 1.0, 1.05}, 0.1));
    EXPECT_EQ(d.bound(0, 1), 2);
    EXPECT_EQ(d.bound(0, 2), 6);
    // Balanced: nothing moves.
    EXPECT_FALSE(d.rebalance({1.0, 1.0, 1.0}, 0.1));
    // A slab keeps one cell at least.
    for (int k = 0; k < 5; ++k)
    {
        d.rebalance({5.0, 1.0, 1.0}, 0.1);
    }
    EXPECT_EQ(d.bound(0, 1), 1);
    // The serialised form (the broadcast) gives the same boxes.
    const Decomposition e = Decomposition::deserialize(d.serialize());
    for (int c = 0; c < 9; ++c)
    {
        EXPECT_EQ(e.ownerOf({c, 0, 0}), d.ownerOf({c, 0, 0}));
    }
    EXPECT_EQ(e.haloCells(), 8);
}

} // namespace
