// OpenFOAM-formatted text of a dictionary; re-parses to the same content.
#include "dictionary.H"
#include "dictionaryLexer.H"
#include "dictionaryTextEdit.H"
#include "dictionaryValue.H"
#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace sph
{
std::string keywordText(const std::string& k)
{
    if (isPlainWord(k)) return k;
    Token t;
    t.kind = Token::Kind::string;
    t.text = k;
    return tokensText({t});
}

namespace
{
void writeEntries(std::string& out, const Dictionary& d, int indent, bool blankAfterDicts)
{
    const std::string pad(static_cast<std::size_t>(indent) * 4, ' ');
    for (const Entry& e : d.entries())
    {
        const std::string k = keywordText(e.keyword);
        if (e.isDict())
        {
            out += pad + k + "\n" + pad + "{\n";
            writeEntries(out, *e.dict, indent + 1, false);
            out += pad + "}\n";
            if (blankAfterDicts) out += "\n";
        }
        else if (e.tokens.empty()) out += pad + k + ";\n";
        else out += pad + k + std::string(k.size() < 15 ? 16 - k.size() : 1, ' ') + tokensText(e.tokens) + ";\n";
    }
}
}

std::string Dictionary::toString() const
{
    std::string out;
    if (header_)
    {
        out += "FoamFile\n{\n";
        writeEntries(out, *header_, 1, false);
        out += "}\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    }
    writeEntries(out, *this, 0, true);
    return out;
}

std::string Dictionary::valueText(const Entry& e)
{
    if (!e.isDict()) return tokensText(e.tokens);
    std::string out = "{\n";
    writeEntries(out, *e.dict, 1, false);
    return out + "}";
}

void Dictionary::writeFile(const std::string& path) const { writeFileAtomically(path, toString()); }

void writeFileAtomically(const std::string& path, const std::string& text)
{
    const std::string temp = path + ".tmp" + std::to_string(getpid());
    {
        std::ofstream os(temp, std::ios::binary | std::ios::trunc);
        os << text;
        os.close();
        if (!os)
        {
            std::remove(temp.c_str());
            throw FatalError("Cannot write file", "cannot write '" + temp + "'", SourceLocation{path, 0, 0});
        }
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0)
    {
        std::remove(temp.c_str());
        throw FatalError("Cannot write file", "cannot rename '" + temp + "' to '" + path + "'",
                         SourceLocation{path, 0, 0});
    }
}
}
