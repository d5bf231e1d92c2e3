#pragma once
// Lists of named dictionaries, as in setFieldsDict's
//   regions ( boxToCell { box (0 0 -1) (1 1 1); fieldValues (...); } sphereToCell { ... } );
// The dictionary reader keeps such a list as the tokens of one primitive entry; this turns them
// into Dictionaries again (names may repeat, order is kept), with the tokens' files and lines so
// that errors inside them still point at the right line.

#include "dictionary/Dictionary.H"

#include <string>
#include <vector>

namespace scour::particles
{

struct NamedDictionary
{
    std::string name;
    Dictionary dict;
};

// The entry "key" of "parent" read as a list "( name { ... } ... )" or, when it is a
// sub-dictionary "key { name { ... } ... }", its sub-dictionaries in order.  FatalIOError at the
// offending token for anything else.
std::vector<NamedDictionary> readDictionaryList(const Dictionary& parent, const std::string& key);

} // namespace scour::particles
