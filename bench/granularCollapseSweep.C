// granularCollapseSweep: one planar granular column collapse (the set-up of
// tests/sph/testGranularCollapse.C, tests/sph/GranularCollapseCase.H) with the levers of the a = 6
// run-out as options, run to 4 T and 5 T (T = sqrt(H0/g)), and one line
//   COLLAPSE a=.. across=.. <options> runout/law=.. height/law=.. KE=.. atRest=.. steps=.. wall=..s
// with the run-out (L - L0)/L0 and the final height H/L0 over Lube et al.'s (2005) law, the
// kinetic energy per unit mass [m^2/s^2] at 5 T, and the tests' rest criterion (the front moved
// less than 1 dp from 4 to 5 T, KE < 1e-3 g H0).  Not a test: bench/deviceCollapseSweep runs lists
// of these lines on the GPU (docs/sedimentModel.md, "Granular collapse (session 8)").
//
// Default model: the one of session 9 (GranularCollapseCase.H, muIOnTheStaticCoulombBase), mu(I)
// sand on the static Coulomb base, alpha = 0.1 on the sand's pairs and on its wall pairs, the
// latter as the base's impact damping (only its normal part on the base: -impactDamping 1);
// session 8's: -alphaWall 0; session 7's: -impactDamping 0 (the whole term on the wall pairs);
// muMax = 1000 Pa s, unyielded sand held still, c0 = 10 sqrt(g H0), float.
//
//   body/law: the same run-out of the connected deposit (GranularCollapseCase.H, Deposit),
//   detached: the particles beyond it.
//
// Usage: granularCollapseSweep [-device cpu|cuda] [-a 6] [-across 10]
//          [-alphaSediment 0.1]  artificial viscosity of the pairs with a sand particle
//                                (sphProperties artificialViscosity of the sediment phase)
//          [-alphaWall X]        the same on the sand's pairs with the walls (default
//                                alphaSediment; sphProperties wallArtificialViscosity; 0:
//                                session 8's model)
//          [-impactDamping 0|1]  1: on the base only the normal part of the wall pairs'
//                                artificial viscosity, counted in the base's normal force
//                                (sphProperties baseImpactDamping, BaseImpactDamping.H; default:
//                                the model's, 1 for mu(I), 0 for hbp)
//          [-base static|coulomb|viscous] [-rheology muI|hbp] [-muMax 1000] [-hold 1|0]
//          [-c0 10] (c0 / sqrt(g H0)) [-real float|double] [-history 0] (every that many T: the
//          front and top, one HISTORY line each) [-dump FILE] (the sand's x z at 5 T)
//          [-frames FILE] (at every -history sample and at 5 T: t/T, id, x, z, u, w, rho of each
//          sand particle, one line each: where the particles beyond the connected deposit come
//          from)

#include "GranularCollapseCase.H"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

namespace
{

using namespace scour::sph;
using namespace scour::sph::collapse;

struct Options
{
    std::string device = "cpu";
    double a = 6;
    int across = 10;
    double alphaSediment = 0.1;
    double alphaWall = -1; // < 0: alphaSediment
    std::string base = "static";
    std::string rheology = "muI";
    double muMax = 1000;
    int hold = 1;
    int impactDamping = -1; // baseImpactDamping (BaseImpactDamping.H); < 0: the model's
    double c0 = 10;
    bool doublePrecision = false;
    double history = 0;
    std::string dump;   // file for the sand's x z at 5 T
    std::string frames; // file for the sand's t/T id x z u w at each sample
};

double number(const std::string& option, const std::string& v)
{
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0')
    {
        throw std::invalid_argument("granularCollapseSweep: " + option + " needs a number, not " +
                                    v);
    }
    return x;
}

Options parse(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (i + 1 >= argc)
        {
            throw std::invalid_argument("granularCollapseSweep: option " + a + " needs a value");
        }
        const std::string v = argv[++i];
        if (a == "-device")
        {
            o.device = v;
        }
        else if (a == "-a")
        {
            o.a = number(a, v);
        }
        else if (a == "-across")
        {
            o.across = int(number(a, v));
        }
        else if (a == "-alphaSediment")
        {
            o.alphaSediment = number(a, v);
        }
        else if (a == "-alphaWall")
        {
            o.alphaWall = number(a, v);
        }
        else if (a == "-base")
        {
            o.base = v;
        }
        else if (a == "-rheology")
        {
            o.rheology = v;
        }
        else if (a == "-muMax")
        {
            o.muMax = number(a, v);
        }
        else if (a == "-impactDamping")
        {
            o.impactDamping = int(number(a, v));
        }
        else if (a == "-hold")
        {
            o.hold = int(number(a, v));
        }
        else if (a == "-c0")
        {
            o.c0 = number(a, v);
        }
        else if (a == "-real")
        {
            o.doublePrecision = v == "double";
        }
        else if (a == "-dump")
        {
            o.dump = v;
        }
        else if (a == "-frames")
        {
            o.frames = v;
        }
        else if (a == "-history")
        {
            o.history = number(a, v);
        }
        else
        {
            throw std::invalid_argument("granularCollapseSweep: unknown option " + a);
        }
    }
    if (!(o.a > 0.1 && o.a < 20) || o.across < 4 || o.across > 200 || !(o.alphaSediment >= 0) ||
        !(o.muMax > 0) || !(o.c0 >= 1))
    {
        throw std::invalid_argument("granularCollapseSweep: -a in (0.1, 20), -across in [4, 200], "
                                    "-alphaSediment >= 0, -muMax > 0, -c0 >= 1");
    }
    if (o.base != "static" && o.base != "coulomb" && o.base != "viscous")
    {
        throw std::invalid_argument("granularCollapseSweep: -base static|coulomb|viscous");
    }
    if (o.rheology != "muI" && o.rheology != "hbp")
    {
        throw std::invalid_argument("granularCollapseSweep: -rheology muI|hbp");
    }
    return o;
}

int run(int argc, char** argv)
{
    const Options o = parse(argc, argv);
    Collapse c = column(o.a, o.across, lawRunOut(o.a), o.c0);
    PhaseParameters<double>& sand = c.params.phase[1];
    if (o.rheology == "muI")
    {
        muIOnTheStaticCoulombBase(sand, 32);
    }
    sand.wallFriction = o.base == "static"    ? WallFrictionModel::StaticCoulomb
                        : o.base == "coulomb" ? WallFrictionModel::Coulomb
                                              : WallFrictionModel::Viscous;
    sand.muMax = o.muMax;
    sand.holdUnyielded = o.hold;
    if (o.impactDamping >= 0)
    {
        sand.baseImpactDamping = o.impactDamping;
    }
    sand.artificialAlpha = o.alphaSediment;
    if (o.alphaWall >= 0)
    {
        sand.wallArtificialAlpha = o.alphaWall;
    }
    const double alphaWall =
        sand.wallArtificialAlpha < 0 ? o.alphaSediment : sand.wallArtificialAlpha;
    char options[256];
    std::snprintf(options, sizeof options,
                  "device=%s alphaSediment=%g alphaWall=%g impactDamping=%d base=%s rheology=%s "
                  "muMax=%g hold=%d c0=%g real=%s",
                  o.device.c_str(), o.alphaSediment, alphaWall, sand.baseImpactDamping,
                  o.base.c_str(), o.rheology.c_str(), o.muMax, o.hold, o.c0,
                  o.doublePrecision ? "double" : "float");
    std::FILE* frames = nullptr;
    if (!o.frames.empty())
    {
        frames = std::fopen(o.frames.c_str(), "w");
        if (frames == nullptr)
        {
            throw std::runtime_error("granularCollapseSweep: cannot write " + o.frames);
        }
        std::fprintf(frames, "# t/T id x z u w [m, m/s] rho [kg/m^3] of the sand: %s\n", options);
    }
    auto writeFrame = [&](double t, const ParticleSet& ps)
    {
        for (std::size_t i = 0; frames != nullptr && i < ps.size(); ++i)
        {
            if (isFluid(ps.type[i]))
            {
                std::fprintf(frames, "%g %u %.5f %.5f %.4f %.4f %.2f\n", t, ps.id[i],
                             ps.position[i].x, ps.position[i].z, ps.velocity[i].x, ps.velocity[i].z,
                             ps.density[i]);
            }
        }
    };
    const CollapseRun r = runCollapse(
        c, {o.device, o.doublePrecision}, o.history,
        [&](double t, const Deposit& d, const ParticleSet& ps)
        {
            writeFrame(t, ps);
            std::printf("HISTORY a=%g across=%d %s t/T=%g runout/law=%.4f height/law=%.4f "
                        "KE=%.3e body/law=%.4f\n",
                        o.a, o.across, options, t, d.runOut / lawRunOut(o.a),
                        d.height / lawHeight(o.a), d.kineticEnergy, d.bodyRunOut / lawRunOut(o.a));
            std::fflush(stdout);
        });
    std::printf("COLLAPSE a=%g across=%d %s runout/law=%.4f height/law=%.4f KE=%.3e atRest=%d "
                "frontMoved=%.2fdp body/law=%.4f detached=%zu excluded=%zu steps=%llu wall=%.1fs\n",
                o.a, o.across, options, r.five.runOut / lawRunOut(o.a),
                r.five.height / lawHeight(o.a), r.five.kineticEnergy, atRest(r, c, o.a) ? 1 : 0,
                (r.five.runOut - r.four.runOut) * c.L0 / c.dp, r.five.bodyRunOut / lawRunOut(o.a),
                r.five.detached, r.excluded, static_cast<unsigned long long>(r.steps), r.seconds);
    writeFrame(5, r.final);
    if (frames != nullptr)
    {
        std::fclose(frames);
    }
    if (!o.dump.empty())
    {
        std::FILE* f = std::fopen(o.dump.c_str(), "w");
        if (f == nullptr)
        {
            throw std::runtime_error("granularCollapseSweep: cannot write " + o.dump);
        }
        std::fprintf(f, "# x z [m] of the sand at 5 T: %s\n", options);
        for (std::size_t i = 0; i < r.final.size(); ++i)
        {
            if (isFluid(r.final.type[i]))
            {
                std::fprintf(f, "%.5f %.5f\n", r.final.position[i].x, r.final.position[i].z);
            }
        }
        std::fclose(f);
    }
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    try
    {
        return run(argc, argv);
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "\n--> FOAM FATAL ERROR: %s\n\nFOAM exiting\n", e.what());
        return 1;
    }
}
