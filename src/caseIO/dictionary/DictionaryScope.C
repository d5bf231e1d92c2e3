// Scoped look-ups of $macros: "a.b", ".a", "..a", ":a.b", "/a/b", "../a" (OpenFOAM's dot and
// slash scoping).
#include "dictionary/Dictionary.H"

namespace scour
{

const Entry* Dictionary::findUp(const std::string& key, bool recursive) const
{
    for (const Dictionary* d = this; d; d = recursive ? d->parent_ : nullptr)
    {
        if (const Entry* e = d->findEntry(key, true))
        {
            return e;
        }
    }
    return nullptr;
}

const Entry* Dictionary::findDotScoped(const std::string& key, bool recursive) const
{
    if (key.empty())
    {
        return nullptr;
    }
    if (key[0] == '.')
    {
        // ".x" is this dictionary, "..x" the parent, "...x" the grandparent, ...
        std::size_t dots = 1;
        const Dictionary* d = this;
        while (dots < key.size() && key[dots] == '.')
        {
            d = d->parent_;
            if (!d)
            {
                return nullptr;
            }
            ++dots;
        }
        return d->findDotScoped(key.substr(dots), false);
    }
    std::size_t pos = key.find('.');
    if (pos == std::string::npos)
    {
        return findUp(key, recursive);
    }
    // "a.b.c": the first word must be a dictionary; keys that contain dots themselves
    // ("alpha.water") are tried by extending the first word one component at a time.
    const Entry* e = findUp(key.substr(0, pos), recursive);
    while (!(e && e->isDict()))
    {
        pos = key.find('.', pos + 1);
        e = findUp(key.substr(0, pos), recursive);
        if (pos == std::string::npos)
        {
            return e;
        }
    }
    return e->dict().findDotScoped(key.substr(pos), false);
}

const Entry* Dictionary::findSlashScoped(const std::string& key) const
{
    const Dictionary* d = this;
    std::size_t at = 0;
    bool first = true;
    if (!key.empty() && key[0] == '/')
    {
        d = &topDict();
        at = 1;
        first = false;
    }
    for (;;)
    {
        const std::size_t slash = key.find('/', at);
        const std::string part = key.substr(at, slash == std::string::npos ? slash : slash - at);
        const bool last = slash == std::string::npos;
        if (part.empty() || part == ".")
        {
            if (last)
            {
                return nullptr;
            }
        }
        else if (part == "..")
        {
            d = d->parent_;
            if (!d || last)
            {
                return nullptr;
            }
            first = false;
        }
        else
        {
            const Entry* e = d->findUp(part, first);
            if (last || !e)
            {
                return e;
            }
            if (!e->isDict())
            {
                return nullptr;
            }
            d = &e->dict();
            first = false;
        }
        at = slash + 1;
    }
}

const Entry* Dictionary::findScoped(const std::string& scopedKey) const
{
    if (scopedKey.empty())
    {
        return nullptr;
    }
    if (scopedKey[0] == ':' || scopedKey[0] == '^')
    {
        return topDict().findDotScoped(scopedKey.substr(1), false);
    }
    if (scopedKey.find('/') != std::string::npos)
    {
        return findSlashScoped(scopedKey);
    }
    return findDotScoped(scopedKey, true);
}

} // namespace scour
