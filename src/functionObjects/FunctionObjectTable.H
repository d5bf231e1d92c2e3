#pragma once
// Run-time selection of function objects by their `type`: a name -> constructor table.  The
// built-in types are listed in FunctionObjectTable.C (an explicit list: static registration
// objects in a static library are dropped by the linker when nothing references their file).

#include "FunctionObject.H"

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace scour::functionObjects
{

using FunctionObjectConstructor = std::function<std::unique_ptr<FunctionObject>(
    const std::string& name, const Dictionary& dict, const RunContext& context)>;

class FunctionObjectTable
{
public:
    // The table, with the built-in types.
    static std::map<std::string, FunctionObjectConstructor>& table();
    // Adds (or replaces) a type.
    static void add(const std::string& type, FunctionObjectConstructor constructor);
    // FatalIOError at the `type` entry, listing the valid types, when unknown.
    static std::unique_ptr<FunctionObject> create(const std::string& name, const Dictionary& dict,
                                                  const RunContext& context);
};

} // namespace scour::functionObjects
