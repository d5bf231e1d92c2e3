#pragma once
// The time loop of a ScourSPH solver bound to a case folder: TimeControl's rules with the
// settings read from <case>/system/controlDict, the start time chosen among the case's time
// directories, the run continued from <start>/uniform/time, controlDict re-read when it
// changes (runTimeModifiable), whole time directories written atomically with their
// uniform/time, and old ones purged (purgeWrite).
//
//   RunTime time(caseDir);
//   time.start();
//   while (time.running())
//   {
//       const double dt = time.advance(sphTimeStep());
//       ... one SPH step of dt ...
//       if (time.writeTime())
//       {
//           time.writeTimeDirectory([&](TimeDirectoryWriter& dir) { cloud.write(dir,
//           time.writeOptions()); });
//       }
//   }

#include "output/TimeDirectoryWriter.H"
#include "time/TimeControl.H"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

namespace scour
{

class RunTime
{
public:
    using label = TimeControl::label;

    // Reads <caseDir>/system/controlDict (FatalIOError naming file, line and keyword).
    explicit RunTime(std::filesystem::path caseDir,
                     TimeControl::Clocks clocks = TimeControl::systemClocks(),
                     TimeControl::WarningHandler warn = {});

    // Chooses the start time (startFrom) among listTimes(caseDir) and continues the index (and
    // deltaT0, and deltaT under adjustTimeStep) stored in its uniform/time.
    void start();

    // Re-reads controlDict first when runTimeModifiable and the file changed; then true while
    // t < endTime - deltaT/2.
    bool running();

    double advance(double deltaT) { return time_->advance(deltaT); }
    double advance() { return time_->advance(); }

    bool writeTime() const { return time_->writeTime(); }
    double value() const { return time_->value(); }
    const std::string& timeName() const { return time_->timeName(); }
    label timeIndex() const { return time_->timeIndex(); }
    double deltaT() const { return time_->deltaT(); }
    const WriteOptions& writeOptions() const { return time_->writeOptions(); }
    const std::filesystem::path& caseDir() const { return caseDir_; }
    void requestWriteNow() noexcept { time_->requestWriteNow(); }
    void requestStopAtWriteNow() noexcept { time_->requestStopAtWriteNow(); }

    TimeControl& control() { return *time_; }
    const TimeControl& control() const { return *time_; }

    // Writes the current time directory as one transaction: uniform/time plus whatever
    // "writeFields" writes into it, committed atomically; then deletes the time directories
    // purgeWrite no longer keeps.  Returns the names deleted.
    std::vector<std::string>
    writeTimeDirectory(const std::function<void(TimeDirectoryWriter&)>& writeFields);

    // Reads <caseDir>/<timeName>/uniform/time when present.
    std::optional<StoredTimeState> readStoredTime(const std::string& timeName) const;

private:
    std::filesystem::path controlDictPath() const { return caseDir_ / "system" / "controlDict"; }
    void readIfModified();

    std::filesystem::path caseDir_;
    std::unique_ptr<TimeControl> time_;
    std::filesystem::file_time_type lastModified_{};
    std::uintmax_t lastSize_ = 0;
};

} // namespace scour
