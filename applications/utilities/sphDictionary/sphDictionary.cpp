// sphDictionary <file> [-entry a/b] [-value] [-set v | -add v | -remove] [-expand] [-keywords]
//
// Prints, queries and edits an OpenFOAM-syntax dictionary, like OpenFOAM's
// foamDictionary. Printing modes write only dictionary text to stdout (no
// banner) so scripts can use them; -expand prints the expanded form.
// Edits run with the usual banner and change the file's text in place, as
// foamDictionary does: only the edited entry's text changes; comments,
// #include/#includeEtc lines, $variables, #eval and the layout stay as written.
//   -set     replaces the value text of an entry written in the file (keyword,
//            indentation and trailing comment kept); an entry defined in an
//            included file or by a $variable copy gets an overriding entry
//            appended at its scope (a note on stderr says so); an absent entry
//            is added as "keyword value;" at the end of its scope, missing
//            sub-dictionaries written as blocks.
//   -add     as -set for an absent entry; an error if it exists.
//   -remove  deletes the entry's lines; an error naming file:line if it is
//            defined in another file.
// The edited text is read again and must give the requested value with
// everything else unchanged (entries using the edited one through $variables
// or #eval may follow it, listed in a note); else the file is left untouched
// and the exit code is 1. The file is replaced through a temporary file and a
// rename.
#include "appCommon/application.H"
#include "dictionary/dictionary.H"
#include "dictionary/dictionaryTextEdit.H"
#include "sphCore/fatalError.H"
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const sph::AppInfo info{
    "sphDictionary",
    "print, query and edit a dictionary file: sphDictionary <file> [options]",
    {{"entry", "a/b", "the entry to print or edit ('/' separates sub-dictionaries)"},
     {"value", "", "with -entry: print only the value text"},
     {"set", "value", "with -entry: set the entry's value text in the file, keeping the rest as written "
                      "(added at the end of its scope if absent; an override appended if it is defined in an "
                      "included file)"},
     {"add", "value", "with -entry: add a new entry at the end of its scope (error if it exists)"},
     {"remove", "", "with -entry: delete the entry's text (error if it is defined in an included file)"},
     {"expand", "", "print the dictionary with #include, $variables and #eval expanded"},
     {"keywords", "", "list the keywords of -entry (or of the top level), one per line"}},
    {}};

bool hasArgument(const std::vector<char*>& args, const char* name)
{
    for (std::size_t k = 1; k < args.size(); ++k)
        if (std::strcmp(args[k], name) == 0) return true;
    return false;
}

// The entry at a scoped key; if absent, the look-up error names the missing
// part, the dictionary, its file and lines, and a near keyword if there is one.
const sph::Entry& scopedEntry(const sph::Dictionary& d, const std::string& key)
{
    if (const sph::Entry* e = d.lookupScoped(key)) return *e;
    const sph::Dictionary* scope = &d;
    std::size_t start = 0;
    for (std::size_t slash; (slash = key.find('/', start)) != std::string::npos; start = slash + 1)
        scope = &scope->subDict(key.substr(start, slash - start));
    return scope->entry(key.substr(start));
}

void run(const sph::ArgList& args, const std::string& file)
{
    using sph::FatalError;
    if (file.empty())
        throw FatalError("Bad command line", "no dictionary file given: sphDictionary <file> [options]");
    const std::string path =
        file[0] == '/' || args.caseDir() == "." ? file : args.caseDir() + "/" + file;
    const std::string key = args.get("entry");
    const int edits = int(args.found("set")) + int(args.found("add")) + int(args.found("remove"));
    if (edits > 1) throw FatalError("Bad command line", "use only one of -set, -add and -remove");
    if ((edits || args.found("value")) && key.empty())
        throw FatalError("Bad command line", "-set, -add, -remove and -value need -entry <a/b>");

    if (edits)
    {
        const std::string text = sph::readFileText(path);
        const sph::TextEdit edit = args.found("set")   ? sph::setInText(path, text, key, args.get("set"))
                                   : args.found("add") ? sph::addInText(path, text, key, args.get("add"))
                                                       : sph::removeInText(path, text, key);
        sph::writeFileAtomically(path, edit.text);
        for (const auto& note : edit.notes) std::cerr << note << std::endl;
        std::cout << (args.found("set") ? "Set " : args.found("add") ? "Added " : "Removed ") << key << " in "
                  << path << std::endl;
        return;
    }
    const sph::Dictionary d = sph::Dictionary::readFile(path);
    if (args.found("keywords"))
    {
        const sph::Dictionary* scope = &d;
        if (!key.empty())
        {
            const sph::Entry& e = scopedEntry(d, key);
            if (!e.isDict())
                throw FatalError("Bad entry", "-keywords: '" + key + "' in " + path + " is not a dictionary", e.where);
            scope = e.dict.get();
        }
        for (const auto& k : scope->keys()) std::cout << k << "\n";
        return;
    }
    if (!key.empty())
    {
        // a variable that a #remove drops again: its value above the #remove
        const std::optional<sph::Dictionary> spared =
            d.lookupScoped(key) ? std::nullopt : sph::readSparing(path, sph::readFileText(path), key);
        const sph::Entry* kept = spared ? spared->lookupScoped(key) : nullptr;
        if (kept) std::cerr << "note: '" << key << "' is dropped again by a #remove; its value above it:" << std::endl;
        const sph::Entry& e = kept ? *kept : scopedEntry(d, key);
        const std::string value = sph::Dictionary::valueText(e);
        if (args.found("value")) std::cout << value << "\n";
        else if (e.isDict()) std::cout << e.keyword << "\n" << value << "\n";
        else std::cout << e.keyword << " " << value << ";\n";
        return;
    }
    std::cout << d.toString();
}

// Printing modes: no banner, errors on stderr, exit code 1.
int runQuiet(int argc, char** argv, const std::string& file)
{
    try
    {
        run(sph::ArgList(info, argc, argv), file);
        std::cout.flush();
        return 0;
    }
    catch (const sph::FatalError& e)
    {
        std::cout.flush();
        std::cerr << e.what() << "\n";
    }
    catch (const std::exception& e)
    {
        std::cout.flush();
        std::cerr << "--> FATAL ERROR: " << e.what() << "\n";
    }
    return 1;
}
}

int main(int argc, char** argv)
{
    std::vector<char*> args(argv, argv + argc);
    std::string file;
    if (args.size() > 1 && args[1][0] != '-')
    {
        file = args[1];
        args.erase(args.begin() + 1);
    }
    const bool banner = hasArgument(args, "-set") || hasArgument(args, "-add") || hasArgument(args, "-remove") ||
                        hasArgument(args, "-help") || hasArgument(args, "--help") || hasArgument(args, "-h");
    const int n = static_cast<int>(args.size());
    args.push_back(nullptr);
    if (!banner) return runQuiet(n, args.data(), file);
    return sph::runApplication(info, n, args.data(), [&](const sph::ArgList& a) { run(a, file); });
}
