#include "time/RunTime.H"

#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "output/UniformTimeWriter.H"
#include "streams/FileContents.H"
#include "time/ControlDict.H"
#include "time/TimeList.H"

namespace scour
{

namespace fs = std::filesystem;

RunTime::RunTime(fs::path caseDir, TimeControl::Clocks clocks, TimeControl::WarningHandler warn)
    : caseDir_(std::move(caseDir))
{
    std::error_code ec;
    lastModified_ = fs::last_write_time(controlDictPath(), ec);
    lastSize_ = fs::file_size(controlDictPath(), ec);
    time_ = std::make_unique<TimeControl>(readTimeSettings(caseDir_), std::move(clocks),
                                          std::move(warn));
}

std::optional<StoredTimeState> RunTime::readStoredTime(const std::string& timeName) const
{
    const fs::path file = caseDir_ / timeName / "uniform" / "time";
    if (!fileOrGzExists(file))
    {
        return std::nullopt;
    }
    const Dictionary dict = Dictionary::read(file);
    StoredTimeState s;
    double v = 0;
    if (dict.readIfPresent("value", v))
    {
        s.value = v;
    }
    std::string name;
    if (dict.readIfPresent("name", name))
    {
        s.name = name;
    }
    long long index = 0;
    if (dict.readIfPresent("index", index))
    {
        s.index = index;
    }
    if (dict.readIfPresent("deltaT", v))
    {
        s.deltaT = v;
    }
    if (dict.readIfPresent("deltaT0", v))
    {
        s.deltaT0 = v;
    }
    return s;
}

void RunTime::start()
{
    time_->start(listTimes(caseDir_),
                 [this](const std::string& name) { return readStoredTime(name); });
}

void RunTime::readIfModified()
{
    std::error_code ec;
    const auto modified = fs::last_write_time(controlDictPath(), ec);
    if (ec)
    {
        return; // being replaced (an editor's rename): looked at again next step
    }
    const auto size = fs::file_size(controlDictPath(), ec);
    if (modified == lastModified_ && size == lastSize_)
    {
        return;
    }
    lastModified_ = modified;
    lastSize_ = size;
    time_->updateSettings(readTimeSettings(caseDir_));
}

bool RunTime::running()
{
    // As OpenFOAM's Time::run(): re-read only while running, then decide again.
    if (time_->running() && time_->runTimeModifiable())
    {
        readIfModified();
    }
    return time_->running();
}

std::vector<std::string>
RunTime::writeTimeDirectory(const std::function<void(TimeDirectoryWriter&)>& writeFields)
{
    {
        TimeDirectoryWriter dir(caseDir_, time_->timeName());
        writeUniformTime(dir, time_->uniformTime(), time_->writeOptions());
        if (writeFields)
        {
            writeFields(dir);
        }
        dir.commit();
    }
    std::vector<std::string> purged = time_->recordWrite();
    for (const std::string& name : purged)
    {
        std::error_code ec;
        fs::remove_all(caseDir_ / name, ec);
        if (ec)
        {
            throw FatalError("purgeWrite: cannot remove time directory \"" +
                             (caseDir_ / name).string() + "\": " + ec.message());
        }
    }
    return purged;
}

} // namespace scour
