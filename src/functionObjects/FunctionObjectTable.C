#include "FunctionObjectTable.H"

#include "SphFieldMinMax.H"
#include "SphProbes.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

namespace scour::functionObjects
{

std::map<std::string, FunctionObjectConstructor>& FunctionObjectTable::table()
{
    // The built-in types; later ones (probes, ...) add a line here.
    static std::map<std::string, FunctionObjectConstructor> t{
        {"sphFieldMinMax",
         [](const std::string& name, const Dictionary& dict,
            const RunContext& context) -> std::unique_ptr<FunctionObject>
         { return std::make_unique<SphFieldMinMax>(name, dict, context); }},
        {"sphProbes",
         [](const std::string& name, const Dictionary& dict,
            const RunContext& context) -> std::unique_ptr<FunctionObject>
         { return std::make_unique<SphProbes>(name, dict, context); }},
    };
    return t;
}

void FunctionObjectTable::add(const std::string& type, FunctionObjectConstructor constructor)
{
    table()[type] = std::move(constructor);
}

std::unique_ptr<FunctionObject> FunctionObjectTable::create(const std::string& name,
                                                            const Dictionary& dict,
                                                            const RunContext& context)
{
    const std::string type = dict.get<std::string>("type");
    const auto it = table().find(type);
    if (it == table().end())
    {
        std::string valid;
        for (const auto& kv : table())
        {
            valid += " " + kv.first;
        }
        const Entry& e = dict.lookupEntry("type");
        throw FatalIOError("Unknown function type " + type + " of function " + name +
                               "; valid function types:" + valid,
                           e.file(), e.line(), "type");
    }
    return it->second(name, dict, context);
}

} // namespace scour::functionObjects
