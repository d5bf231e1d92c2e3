// libFuzzer target: any bytes parsed as a dictionary must give a Dictionary or a scour error;
// nothing else may escape (no crash, no hang, no other exception, no sanitizer report).
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try
    {
        // A file name in a directory without includable files: #include of relative names
        // then fails cleanly instead of reading whatever lies in the working directory.
        const scour::Dictionary d =
            scour::Dictionary::parse(text, "/nonexistent/scourFuzz/system/fuzzDict");
        // Exercise the writer and a look-up on whatever was read.
        const std::string written = d.toString();
        scour::Dictionary::parse(written, "/nonexistent/scourFuzz/system/rewritten");
        d.getOrDefault<double>("endTime", 0.0);
    }
    catch (const scour::FatalIOError&)
    {
    }
    catch (const scour::FatalError&)
    {
    }
    return 0;
}
