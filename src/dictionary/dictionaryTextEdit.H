// Edits of a dictionary file's text, as OpenFOAM's foamDictionary makes them:
// only the edited entry's text changes; comments, #include lines, $variables,
// #eval and the layout stay byte for byte as written.
//
// path names the file (its #includes are read relative to it and errors name
// it); text is its current content; keys are scoped as for Dictionary::set
// ("a/b/c"). Every edit reads the edited text again and checks it gives the
// original dictionary with the edit applied in memory (entries that use the
// edited one through $variables or #eval may follow it); if not, FatalError
// "Edit check failed" and no text.
#pragma once
#include "dictionary.H"
#include <optional>
#include <string>
#include <vector>

namespace sph
{
struct TextEdit
{
    std::string text;                // the whole edited file
    std::vector<std::string> notes;  // one line each: an override was appended, entries that followed
};

// Replaces the value text of an entry written in the file (keyword, layout and
// trailing comment stay). An entry defined elsewhere (#include, #includeEtc, a
// $variable copy or splice) gets an overriding entry appended at its scope, and
// a note. An absent entry is added as "keyword value;" at the end of its scope,
// missing sub-dictionaries written as blocks, indented as the scope is.
TextEdit setInText(const std::string& path, const std::string& text, const std::string& scopedKey,
                   const std::string& valueText, const std::string& etcDir = "");
// As setInText for an absent entry; FatalError "Entry exists" if it is present.
TextEdit addInText(const std::string& path, const std::string& text, const std::string& scopedKey,
                   const std::string& valueText, const std::string& etcDir = "");
// Deletes the entry's text: its lines (with a trailing comment) when it has
// them to itself, else just its span. FatalError "Cannot remove" naming the
// file:line where it is defined if that is not this file's text.
TextEdit removeInText(const std::string& path, const std::string& text, const std::string& scopedKey,
                      const std::string& etcDir = "");

// The dictionary of the file's text read as if its #remove directives spared
// key (a variable they drop again, such as a tutorial's geometry parameter);
// nothing when no #remove names key. -entry prints such a variable from it,
// and setInText sets it where the text defines it.
std::optional<Dictionary> readSparing(const std::string& path, const std::string& text, const std::string& key,
                                      const std::string& etcDir = "");

// The file's text, read as Dictionary::readFile reads it (a regular file of at most 16 MiB).
std::string readFileText(const std::string& path);

// Writes text to path through a temporary file and a rename, so a failed
// write never leaves a half-written file.
void writeFileAtomically(const std::string& path, const std::string& text);
}
