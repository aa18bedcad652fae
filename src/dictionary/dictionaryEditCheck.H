// The check after a text edit: the edited file, read again, must give the
// expected dictionary (the original with the edit applied in memory).
#pragma once
#include "dictionary.H"
#include <string>
#include <vector>

namespace sph
{
// Compares actual (the edited text, read) with expected, the header included.
// The edited key must have its expected value (or be absent after a removal);
// every other entry must be unchanged, except one whose value comes from
// $variables or #eval and so may follow the edit. Returns the scoped keys of
// those that changed; throws FatalError "Edit check failed" on any other
// difference, naming the entry.
std::vector<std::string> checkEdit(const Dictionary& expected, const Dictionary& actual,
                                   const std::string& editedKey, const std::string& path);
}
