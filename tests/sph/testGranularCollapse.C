// Planar granular column collapse (issue 5; label physics): a dry sand column of width L0 and
// height H0 = a L0 against a wall, released onto a floor, against the planar scaling laws of Lube,
// Huppert, Sparks & Freundt (2005, Phys. Rev. E 72:041301) in
// shared/data/validation/granular_column_collapse_scaling_laws.csv.
//
// Why Lube et al. (2005): their experiments are planar (quasi-2-D) with a back wall, as this
// set-up, and used sands and other rough grains, the material of the model (phi = 32 degrees, the
// sand of testSedimentBed).  Lajeunesse, Monnier & Homsy (2005) used glass beads (a lower
// friction), Balmforth & Kerswell (2005) give material-dependent prefactors only.  The laws:
//   (L_inf - L0)/L0 = 1.2 a (a < 2.3), 1.9 a^(2/3) (a > 2.3);
//   H_inf/L0 = a (a < 1.15), a^0.4 (a > 1.15)
// (the data file marks them secondary/memory: taken from secondary sources).
//
// What is asserted, and what is not (docs/sedimentModel.md, "Planar granular column collapse"):
// the final heights at a = 0.5 and 2 within 15% of the law (the tolerance), and that the
// deposit has come to rest by 5 sqrt(H0/g) (Lube et al. 2004: t_inf = 3 sqrt(H0/g)).  Not
// asserted, because the model does not meet them: the run-outs, 40% short of the law at a = 0.5
// and 2 (57% at a = 6), and the a = 6 column (its height 18% high, still moving at 5 T; 2-4 min
// on one core; tutorials/granularCollapse2D runs it).  The doc gives the measurements, the
// viscous operators tried (sessions 3 and 4: the full div(2 mu D') from the neighbours' lagged
// velocity gradients lengthens the run-outs but lowers the a = 2 height below 15%) and the cost
// of resolution.  Session 5 measured the Coulomb base (sphProperties wallFriction coulomb, tested
// at the end of this file): a = 2 run-out 0.92 and height 0.86 of the law, a = 6 height 1.06,
// but the a = 0.5 and 6 run-outs 0.74 and 0.75 and the 42-degree wedge of testSedimentBed
// resting 3.3 degrees below phi (the issue allows 3), so these tests keep the default walls.
// Session 6 measured the mu(I) rheology (rheology { model muI; }): mu(I) sand on the Coulomb base
// at 16 particles across meets five of the six numbers (the a = 6 run-out is 0.76 of the law) and
// that base fails the wedge; its a = 0.5 case and a glass-bead one against Lajeunesse et al.
// (2005) follow.  Session 7: the static Coulomb base (wallFriction staticCoulomb), with which the
// same mu(I) sand keeps the wedge (testSedimentBed) and meets five of the six numbers (a = 0.5 at
// 20 across, asserted; a = 2 and the a = 6 height at 16 across; the a = 6 run-out 0.78).
// Session 8: the same without the artificial viscosity on the sand's wall pairs
// (wallArtificialViscosity 0, GranularCollapseCase.H), which brings the a = 6 run-out to 0.917
// at 16 across and keeps the rest; the three aspect ratios at 20 across are the GPU executable's
// tests (testGranularCollapseCuda).  Session 9: by the connected deposit's run-out (below) that
// model's a = 2 run-out was 0.715 of the law at 16 across (three lone particles slid 0.45-0.8 L0
// ahead: without any damping of their approach to the base they sank into the walls' pressure
// cushion, with a normal force below their weight, and slid on at 0.45 g instead of
// tan(phi) g = 0.62 g), and a = 6 0.838; the wall pairs' artificial viscosity back as the base's
// impact damping (its normal part only, counted in the base's normal force: baseImpactDamping,
// BaseImpactDamping.H; GranularCollapseCase.H) gives a = 2 0.904 and a = 6 (below) at 16 across.
//
// The run-out measured (GranularCollapseCase.H, Deposit::bodyRunOut): the front of the connected
// deposit, its last particle before the first gap of more than 2 dp along the floor.  Why: Lube
// et al. (2004, 2005) and Lajeunesse et al. (2005) measure L_inf at the front of the continuous
// deposit; a particle of 2.5-5 mm (five to ten grains) that slid ahead of it on its own is not
// part of it.  The furthest particle's edge (Deposit::runOut, the measure of sessions 4-8) is
// printed beside it, and asserted within 30%: it bounds the connected front from above (a lone
// particle ahead), the connected measure from below (a tail broken by one gap), so the two
// together say that the deposit does not end in a sparse tail that the 15% hides.
//
// The tolerance, 15%: the issue's.  Not tighter, because the laws are empirical fits whose
// prefactor depends on the material (1.2 a for Lube et al.'s sands, 1.8 a for Lajeunesse et al.'s
// glass beads; the data file has them from secondary sources), the model's sand is not theirs
// (phi = 32 degrees, mu(I) constants of glass beads shifted to tan(phi)), and at 10-20 particles
// across the run-outs still change by 5-15% with the resolution (docs/sedimentModel.md).
#include "GranularCollapseCase.H"
#include "SphTestCases.H"

#include "core/FinaliseParameters.H"
#include "physics/BaseImpactDamping.H"
#include "physics/SedimentArtificialViscosity.H"
#include "physics/WallFriction.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace scour::sph;
using namespace scour::sph::test;
using namespace scour::sph::collapse;

namespace
{

// Runs to 4 T and 5 T (T = sqrt(H0/g)), checks that the deposit is at rest and that no particle
// was excluded, and returns the deposit at 5 T (the law's run-out and height are printed, the
// run-out by both measures: the connected deposit's, which the tests assert within 15%, and the
// furthest particle's).
Deposit collapseAgainst(const Collapse& c, double a, const char* law, double runOut, double height)
{
    const CollapseRun r = runCollapse(c, {testBackend(), false});
    const Deposit& five = r.five;
    std::cout << "a = " << a << ", " << std::lround(c.L0 / c.dp)
              << " particles across L0: the connected deposit's run-out " << five.bodyRunOut << " ("
              << law << " " << runOut << ", ratio " << five.bodyRunOut / runOut << "), "
              << five.detached << " particles beyond it, the furthest particle's run-out "
              << five.runOut << " (ratio " << five.runOut / runOut << "), height " << five.height
              << " (" << law << " " << height << ", ratio " << five.height / height
              << "), kinetic energy " << five.kineticEnergy << " m^2/s^2, the front moved "
              << (five.runOut - r.four.runOut) * c.L0 / c.dp << " dp from 4 T to 5 T (" << r.seconds
              << " s)\n";
    EXPECT_EQ(r.excluded, 0u);
    // At rest (GranularCollapseCase.H, atRest): the front moves by less than 1 dp between 4 T and
    // 5 T, and the kinetic energy per unit mass is below 1e-3 g H0 (the potential energy released
    // is of the order of g H0 / 4; measured 6e-6 g H0 and less).
    EXPECT_LT(std::fabs(five.runOut - r.four.runOut) * c.L0, c.dp);
    EXPECT_LT(five.kineticEnergy, 1e-3 * g * a * c.L0);
    return five;
}

// The run-out and the final height against the law: the connected deposit's run-out and the
// height within 15% (the tolerance), the furthest particle's run-out within 30% (see the
// head of the file: a tail or lone particles beyond the connected deposit of more than about 15%
// of the law).
void expectRunOutAndHeight(const Deposit& d, double runOutLaw, double heightLaw)
{
    EXPECT_NEAR(d.bodyRunOut / runOutLaw, 1.0, 0.15);
    EXPECT_NEAR(d.runOut / runOutLaw, 1.0, 0.3);
    EXPECT_NEAR(d.height / heightLaw, 1.0, 0.15);
}

#ifndef SCOUR_GRANULAR_COLLAPSE_GPU_RESOLUTION
void collapseAgainstLube(double a, int across)
{
    const Deposit d = collapseAgainst(column(a, across, lawRunOut(a)), a, "Lube 2005", lawRunOut(a),
                                      lawHeight(a));
    // The final height within 15% of the law (the tolerance).
    EXPECT_NEAR(d.height / lawHeight(a), 1.0, 0.15);
}

#endif

} // namespace

// The CPU cases (testGranularCollapse); the GPU executable testGranularCollapseCuda has only the
// three cases at the GPU's resolution at the end of the file.
#ifndef SCOUR_GRANULAR_COLLAPSE_GPU_RESOLUTION
// Measured (2026-12-13, 10 particles across L0, one core), over the law:
//   a = 0.5: run-out 0.36 (0.60 of 0.60), height 0.50 (0.99 of 0.50), kinetic energy 2e-7 m^2/s^2,
//            4-10 s;
//   a = 2:   run-out 1.44 (0.60 of 2.40), height 1.19 (0.90 of 1.32), kinetic energy 6e-6 m^2/s^2,
//            23-37 s on a quiet core (64 s under load).
// The heights pass the 15%; the run-outs do not and are only printed.
TEST(GranularCollapse, AspectRatio0p5FinalHeightFollowsLube2005)
{
    collapseAgainstLube(0.5, 10);
}

TEST(GranularCollapse, AspectRatio2FinalHeightFollowsLube2005)
{
    collapseAgainstLube(2, 10);
}

// The Coulomb base of cohesionless sediment (sphProperties wallFriction coulomb, WallFriction.H;
// measured on these collapses in docs/sedimentModel.md, "Granular collapse (session 5)", not
// the default): the tangential part of the wall neighbours' viscous acceleration is bounded by
// tan(phi) times their normal (pressure) acceleration, on walls whose normal is within 45
// degrees of -g; the normal part, a side wall and a force below the bound are left as they are.
// Exact arithmetic on a few hand cases (1e-12: a square root and a division).
TEST(GranularCollapse, CoulombBaseBoundsTheTangentialWallForce)
{
    const double t = std::tan(32 * pi / 180);
    const Vec3<double> down{0, 0, -g};
    auto near = [](const Vec3<double>& a, const Vec3<double>& b)
    {
        EXPECT_NEAR(a.x, b.x, 1e-12);
        EXPECT_NEAR(a.y, b.y, 1e-12);
        EXPECT_NEAR(a.z, b.z, 1e-12);
    };
    // A particle sliding along +x on the floor: the wall drags it by 3 m/s^2 and pushes it up by
    // 2 m/s^2; the drag is cut to tan(phi) x 2, the viscous normal part 0.5 is kept.
    const Vec3<double> drag{-3, 0, 0.5};
    near(coulombWallFriction(drag, Vec3<double>{0, 0, 2}, t, down), {-2 * t, 0, 0.5});
    // Below the bound: unchanged.
    near(coulombWallFriction(Vec3<double>{-1, 0, 0}, Vec3<double>{0, 0, 2}, t, down), {-1, 0, 0});
    // A side wall (normal along x) and a normal 50 degrees from the vertical: unchanged; at 40
    // degrees it is a base: the part of the drag across the normal n is cut to tan(phi) x 2.
    near(coulombWallFriction(drag, Vec3<double>{2, 0, 0}, t, down), drag);
    const double a50 = 50 * pi / 180, a40 = 40 * pi / 180;
    const Vec3<double> n50{std::sin(a50), 0, std::cos(a50)}, n40{std::sin(a40), 0, std::cos(a40)};
    near(coulombWallFriction(drag, n50 * 2.0, t, down), drag);
    const Vec3<double> normal40 = n40 * dot(drag, n40);
    const Vec3<double> tangential40 = drag - normal40;
    const double bound = 2 * t / std::sqrt(dot(tangential40, tangential40));
    ASSERT_LT(bound, 1.0); // the set-up: this drag exceeds the bound
    near(coulombWallFriction(drag, n40 * 2.0, t, down), normal40 + tangential40 * bound);
    // A drag along a side wall (normal along x): unchanged with gravity; without gravity every
    // wall is a base and it is cut.
    const Vec3<double> alongSide{-0.5, 0, 3};
    near(coulombWallFriction(alongSide, Vec3<double>{2, 0, 0}, t, down), alongSide);
    near(coulombWallFriction(alongSide, Vec3<double>{2, 0, 0}, t, Vec3<double>{0, 0, 0}),
         {-0.5, 0, 2 * t});
}

#endif

#ifndef SCOUR_GRANULAR_COLLAPSE_GPU_RESOLUTION
// The mu(I) rheology (sphProperties rheology { model muI; }, physics/MuIRheology.H; measured on
// these collapses in docs/sedimentModel.md, "mu(I) rheology (session 6)") with the friction of
// Jop, Forterre & Pouliquen's (2006) glass beads, mu_s = tan(20.9 deg), mu_2 = tan(32.76 deg),
// I0 = 0.279, d = 0.5 mm (rho_s = 2650 kg/m^3, the grains of the column above; glass, 2500,
// changes I by 3%), on the Coulomb base (wallFriction coulomb), against the planar law of the
// same material, glass beads: Lajeunesse, Monnier & Homsy (2005), (L_inf - L0)/L0 = 1.8 a
// (a < 3), H_inf/L0 = a (a < 0.7).  At a = 0.5 both are within the 15%: measured run-out
// 1.02 and height 0.90 of the law, at rest, 3-5 s on a quiet core (10-12 s under load).  Not at
// a = 2 (run-out 1.19, height 0.68: the body spreads, the trade-off of the earlier sessions) nor
// a = 6 (1.35, 0.97), so only a = 0.5 is asserted.  At 16 particles across it holds (run-out
// 1.12, height 0.94 of the law, 22 s).
TEST(GranularCollapse, MuIGlassBeadsAspectRatio0p5FollowsLajeunesse2005)
{
    const double a = 0.5, runOutLaw = 1.8 * a, heightLaw = a;
    Collapse c = column(a, 10, runOutLaw);
    muIOnTheCoulombBase(c.params.phase[1], 20.9, std::tan(32.76 * pi / 180));
    expectRunOutAndHeight(collapseAgainst(c, a, "Lajeunesse 2005", runOutLaw, heightLaw), runOutLaw,
                          heightLaw);
}

// mu(I) with the sand's friction, mu_s = tan(32 deg), mu_2 = mu_s + tan(32.76 deg) - tan(20.9
// deg) (Jop et al.'s increment: no calibrated mu(I) of a rough sand at hand), on the Coulomb base,
// 16 particles across L0, against the sand law of Lube et al. (2005).  Measured (16 across, to
// 5 T): a = 0.5 run-out 0.95, height 1.00 of the law (22-29 s); a = 2 0.96 and 0.854 (about
// 140 s: not in CI); a = 6 0.76 and 1.03 (787 s).  At 10 across the same model gives 0.76 and
// 0.99 (a = 2: 1.09, 0.80): docs/sedimentModel.md, "mu(I) rheology (session 6)", says why the
// thin front needs the resolution.
TEST(GranularCollapse, MuISandAspectRatio0p5At16AcrossFollowsLube2005)
{
    const double a = 0.5;
    Collapse c = column(a, 16, lawRunOut(a));
    muIOnTheCoulombBase(c.params.phase[1], 32, 0);
    expectRunOutAndHeight(collapseAgainst(c, a, "Lube 2005", lawRunOut(a), lawHeight(a)),
                          lawRunOut(a), lawHeight(a));
}

// The static Coulomb base (sphProperties wallFriction staticCoulomb, WallFriction.H): on the base
// the normal part of the viscous wall acceleration and the tangential part of the holding one
// (the wall term at muMax) bounded by tan(phi) times the walls' normal (pressure) acceleration; a
// side wall keeps the viscous term.  Exact arithmetic on hand cases (1e-12).
TEST(GranularCollapse, StaticCoulombBaseHoldsUpToTheBoundAndSlidesAtIt)
{
    const double t = std::tan(32 * pi / 180);
    const Vec3<double> down{0, 0, -g}, up{0, 0, 2};
    auto near = [](const Vec3<double>& a, const Vec3<double>& b)
    {
        EXPECT_NEAR(a.x, b.x, 1e-12);
        EXPECT_NEAR(a.y, b.y, 1e-12);
        EXPECT_NEAR(a.z, b.z, 1e-12);
    };
    // The particle's own viscous drag is weak (0.1: a small mu_i), the holding force 1 is below
    // the bound 2 tan(phi) = 1.25: held with 1, the viscous normal part 0.5 kept.
    const Vec3<double> weak{-0.1, 0, 0.5};
    near(staticCoulombWallFriction(weak, Vec3<double>{-1, 0, 7}, up, t, down), {-1, 0, 0.5});
    // The holding force 3 beyond the bound: it slides with the Coulomb force 2 tan(phi) against
    // the slip, whatever the particle's own drag (the Coulomb form would keep 0.1).
    near(staticCoulombWallFriction(weak, Vec3<double>{-3, 0, 7}, up, t, down), {-2 * t, 0, 0.5});
    near(coulombWallFriction(weak, up, t, down), weak);
    // A side wall (normal along x): the viscous term unchanged.
    near(staticCoulombWallFriction(weak, Vec3<double>{-3, 0, 7}, Vec3<double>{2, 0, 0}, t, down),
         weak);
    // A base tilted by 30 degrees: the holding force across the normal is bounded, along the
    // normal the viscous part is kept.
    const double a30 = 30 * pi / 180;
    const Vec3<double> n30{std::sin(a30), 0, std::cos(a30)};
    const Vec3<double> hold{-4, 0, 1};
    const Vec3<double> across = hold - n30 * dot(hold, n30);
    const double scale = 2 * t / std::sqrt(dot(across, across));
    ASSERT_LT(scale, 1.0); // the set-up: this holding force exceeds the bound
    near(staticCoulombWallFriction(weak, hold, n30 * 2.0, t, down),
         n30 * dot(weak, n30) + across * scale);
}

// The artificial viscosity of the pairs with sediment (sphProperties artificialViscosity of a
// sediment phase, SedimentArtificialViscosity.H): the sediment's coefficient on its pairs, the
// smaller of two sediments', sphDict's alpha on liquid pairs; not given, finaliseParameters sets
// sphDict's alpha, so that the default is unchanged (exact: copies); on the sediment's wall pairs
// wallArtificialViscosity, by default the sediment's coefficient.
TEST(GranularCollapse, SedimentPairsTakeTheSedimentsArtificialViscosity)
{
    EXPECT_EQ(sedimentPairArtificialAlpha(0.1, false, 0.1, false, 0.1), 0.1);
    EXPECT_EQ(sedimentPairArtificialAlpha(0.1, true, 0.0, false, 0.1), 0.0);
    EXPECT_EQ(sedimentPairArtificialAlpha(0.1, false, 0.1, true, 0.02), 0.02);
    EXPECT_EQ(sedimentPairArtificialAlpha(0.1, true, 0.05, true, 0.02), 0.02);
    EXPECT_EQ(sedimentPairArtificialAlpha(0.1, true, 0.02, true, 0.05), 0.02);
    Collapse c = column(0.5, 10, lawRunOut(0.5));
    Parameters<double> byDefault = c.params;
    finaliseParameters(byDefault);
    EXPECT_EQ(byDefault.phase[1].artificialAlpha, c.params.alpha);
    EXPECT_EQ(byDefault.phase[0].artificialAlpha, c.params.alpha);
    Parameters<double> own = c.params;
    own.phase[1].artificialAlpha = 0;
    finaliseParameters(own);
    EXPECT_EQ(own.phase[1].artificialAlpha, 0.0);
    EXPECT_EQ(convertParameters<float>(own).phase[1].artificialAlpha, 0.0f);
    EXPECT_EQ(convertParameters<float>(byDefault).phase[1].artificialAlpha, 0.1f);
    // The wall pairs: the sediment's coefficient unless given.
    EXPECT_EQ(byDefault.phase[1].wallArtificialAlpha, c.params.alpha);
    EXPECT_EQ(own.phase[1].wallArtificialAlpha, 0.0);
    Parameters<double> wall = c.params;
    wall.phase[1].wallArtificialAlpha = 0.02;
    finaliseParameters(wall);
    EXPECT_EQ(wall.phase[1].artificialAlpha, c.params.alpha);
    EXPECT_EQ(wall.phase[1].wallArtificialAlpha, 0.02);
    EXPECT_EQ(convertParameters<float>(wall).phase[1].wallArtificialAlpha, 0.02f);
}

// The base's impact damping (sphProperties baseImpactDamping, BaseImpactDamping.H): on the base
// the normal part of the wall pairs' artificial acceleration (flagged as the base's, to be
// counted in its normal force), on a side wall all of it; a normal part towards the base (not
// one of an approaching pair's pushes) is dropped.  Exact arithmetic on hand cases (1e-12); the
// flag is copied to float parameters.
TEST(GranularCollapse, BaseImpactDampingKeepsTheNormalPartOnTheBase)
{
    const Vec3<double> down{0, 0, -g};
    bool onBase = false;
    auto near = [](const Vec3<double>& a, const Vec3<double>& b)
    {
        EXPECT_NEAR(a.x, b.x, 1e-12);
        EXPECT_NEAR(a.y, b.y, 1e-12);
        EXPECT_NEAR(a.z, b.z, 1e-12);
    };
    // Sliding along +x on the floor: the drag -3 dropped, the push 2 off the floor kept.
    near(baseImpactDamping(Vec3<double>{-3, 0, 2}, Vec3<double>{0, 0, 5}, down, onBase), {0, 0, 2});
    EXPECT_TRUE(onBase);
    // A side wall (normal along x): all of it, not the base's.
    near(baseImpactDamping(Vec3<double>{-3, 0, 2}, Vec3<double>{5, 0, 0}, down, onBase),
         {-3, 0, 2});
    EXPECT_FALSE(onBase);
    // A base tilted by 30 degrees: the part along its normal n.
    const double a30 = 30 * pi / 180;
    const Vec3<double> n30{std::sin(a30), 0, std::cos(a30)};
    const Vec3<double> push{-1, 0, 4};
    near(baseImpactDamping(push, n30 * 3.0, down, onBase), n30 * dot(push, n30));
    EXPECT_TRUE(onBase);
    // Towards the base: nothing.
    near(baseImpactDamping(Vec3<double>{1, 0, -2}, Vec3<double>{0, 0, 5}, down, onBase), {0, 0, 0});
    Collapse c = column(0.5, 10, lawRunOut(0.5));
    EXPECT_EQ(c.params.phase[1].baseImpactDamping, 0); // off by default
    muIOnTheStaticCoulombBase(c.params.phase[1], 32);
    finaliseParameters(c.params);
    EXPECT_EQ(convertParameters<float>(c.params).phase[1].baseImpactDamping, 1);
    // The model's wall pairs keep the sand's alpha.
    EXPECT_EQ(c.params.phase[1].wallArtificialAlpha, c.params.alpha);
}

// The one model of session 9: mu(I) sand (as above) on the static Coulomb base, the wall pairs'
// artificial viscosity as the base's impact damping (GranularCollapseCase.H), against Lube et al.
// (2005).  Measured (5 T, over the law: connected deposit's run-out, furthest particle's, height;
// docs/sedimentModel.md, "Granular collapse (session 9)"): a = 0.5 at 16 across 0.953, 0.953,
// 0.997 and at 20 across 0.914, 0.914, 0.999; a = 2 at 16 across 0.904, 0.9965, 0.865; a = 6 at
// 16 across 0.886, 0.886, 1.130.  Session 8's model (no artificial viscosity on the wall
// pairs): a = 0.5 at 20 across 0.904 (nothing beyond), height 0.999; a = 2 at 16 across 0.715,
// 1.056, 0.887; a = 6 at 16 across 0.838, 0.917, 1.085.  The a = 0.5 run-out depends on the
// resolution (0.64, 0.80 and 0.90 of the law at 10, 16 and 20 across with session 8's model) and
// a = 2 and 6 need 16 across (3.5 and 16 min on one quiet core), so CI runs a = 0.5 at 20 across:
// about 46 s on one quiet core (85-245 s at a load average of 3-8).
TEST(GranularCollapse, MuISandOnTheStaticCoulombBaseAspectRatio0p5At20AcrossFollowsLube2005)
{
    const double a = 0.5;
    Collapse c = column(a, 20, lawRunOut(a));
    muIOnTheStaticCoulombBase(c.params.phase[1], 32);
    expectRunOutAndHeight(collapseAgainst(c, a, "Lube 2005", lawRunOut(a), lawHeight(a)),
                          lawRunOut(a), lawHeight(a));
}

#endif

#ifdef SCOUR_GRANULAR_COLLAPSE_GPU_RESOLUTION
// The six collapse numbers with the one model (mu(I) sand on the static Coulomb base, the
// wall pairs' artificial viscosity as the base's impact damping) at 20 particles across L0, on
// the GPU only (testGranularCollapseCuda): on one CPU core a = 2 takes about 10 min and a = 6
// about 40 min at this resolution.  Each case as above: at rest by 5 T, no particle excluded, the
// connected deposit's run-out and the final height within 15% of Lube et al. (2005) (a = 6: the
// branch 1.9 a^(2/3) for a > 2.3 and a^0.4 for a > 1.15), the furthest particle's run-out within
// 30%.  Measured on the CPU: a = 0.5 at 20 across 0.914, 0.914, 0.999; a = 2 and 6 at 16 across
// 0.904, 0.9965, 0.865 and 0.886, 0.886, 1.130 (docs/sedimentModel.md, "Granular collapse
// (session 9)"); a = 2 at 20 across 0.934, 0.934, 0.884 (18 min on the CPU at a load of 4-5);
// a = 6 at 20 across through tutorials/granularCollapse2D (session 10, 42 min on the CPU): 0.983,
// 0.983, 1.148, the height at its bound and still falling at 5 T (docs/validation.md).
namespace
{

void muISandOnTheStaticCoulombBaseAt20Across(double a)
{
    Collapse c = column(a, 20, lawRunOut(a));
    muIOnTheStaticCoulombBase(c.params.phase[1], 32);
    expectRunOutAndHeight(collapseAgainst(c, a, "Lube 2005", lawRunOut(a), lawHeight(a)),
                          lawRunOut(a), lawHeight(a));
}

} // namespace

TEST(GranularCollapse, MuISandOnTheStaticCoulombBaseAspectRatio0p5At20AcrossFollowsLube2005)
{
    muISandOnTheStaticCoulombBaseAt20Across(0.5);
}

TEST(GranularCollapse, MuISandOnTheStaticCoulombBaseAspectRatio2At20AcrossFollowsLube2005)
{
    muISandOnTheStaticCoulombBaseAt20Across(2);
}

TEST(GranularCollapse, MuISandOnTheStaticCoulombBaseAspectRatio6At20AcrossFollowsLube2005)
{
    muISandOnTheStaticCoulombBaseAt20Across(6);
}
#endif
