#include "RunState.H"

#include "dictionary/Dictionary.H"

namespace scour::sphCase
{

namespace fs = std::filesystem;

void writeRunState(TimeDirectoryWriter& dir, const RunState& s)
{
    Dictionary d("sphState");
    d.set("time", s.time);
    d.set("steps", static_cast<long long>(s.steps));
    d.set("lastDeltaT", s.lastDeltaT);
    d.set("writeOrigin", s.writeOrigin);
    d.set("normalCoordinate", s.normalCoordinate);
    d.set("excluded", static_cast<long long>(s.excluded));
    d.set("c0", s.c0);
    d.set("domainMin", s.domainMin);
    d.set("domainMax", s.domainMax);
    d.set("backend", s.backend);
    d.set("precision", std::string(s.doublePrecision ? "double" : "single"));
    dir.writeFile("uniform/sphState",
                  d.toFileString("dictionary", "sphState", dir.location("uniform")));
}

std::optional<RunState> readRunState(const fs::path& timeDir)
{
    const fs::path f = timeDir / "uniform" / "sphState";
    if (!fs::exists(f))
    {
        return std::nullopt;
    }
    const Dictionary d = Dictionary::read(f);
    RunState s;
    s.time = d.get<double>("time");
    s.steps = static_cast<std::uint64_t>(d.get<long long>("steps"));
    s.lastDeltaT = d.getOrDefault<double>("lastDeltaT", 0.0);
    s.writeOrigin = d.getOrDefault<double>("writeOrigin", 0.0);
    s.normalCoordinate = d.getOrDefault<double>("normalCoordinate", 0.0);
    s.excluded = static_cast<std::uint64_t>(d.getOrDefault<long long>("excluded", 0));
    s.c0 = d.get<double>("c0");
    s.domainMin = d.get<std::array<double, 3>>("domainMin");
    s.domainMax = d.get<std::array<double, 3>>("domainMax");
    s.backend = d.getOrDefault<std::string>("backend", "cpu");
    s.doublePrecision = d.getOrDefault<std::string>("precision", "single") == "double";
    return s;
}

} // namespace scour::sphCase
