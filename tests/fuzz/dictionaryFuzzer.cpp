// libFuzzer target of the dictionary parser. Any input may be rejected with a
// FatalError, but nothing may crash, hang or leak; and whatever parses must
// write back to text that parses to the same content.
#include "dictionary/dictionary.H"
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
// Exercise the typed getters on every entry (errors are expected, crashes not).
void readEverything(const sph::Dictionary& d)
{
    for (const auto& e : d.entries())
    {
        const std::string& k = e.keyword;
        const auto quietly = [](auto&& f) {
            try { f(); } catch (const sph::FatalError&) {}
        };
        quietly([&] { d.getScalar(k, &sph::dimVelocity); });
        quietly([&] { d.getInt(k); });
        quietly([&] { d.getBool(k); });
        quietly([&] { d.getChoice(k, {"linear", "cubic"}); });
        quietly([&] { d.getVector(k); });
        quietly([&] { d.getScalarList(k); });
        quietly([&] { d.getWordList(k); });
        quietly([&] { d.getVectorList(k); });
        quietly([&] { d.checkKeywords({"a", "b"}); });
        if (e.isDict()) readEverything(*e.dict);
    }
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    sph::Dictionary d;
    try
    {
        d = sph::Dictionary::parseString(text, "fuzz.dict");
    }
    catch (const sph::FatalError&)
    {
        return 0;
    }
    readEverything(d);
    const std::string written = d.toString();
    try
    {
        const sph::Dictionary again = sph::Dictionary::parseString(written, "written.dict");
        if (again.toString() == written) return 0;
        std::fprintf(stderr, "toString() does not re-parse to the same content:\n%s\n---\n%s\n", written.c_str(),
                     again.toString().c_str());
    }
    catch (const sph::FatalError& e)
    {
        std::fprintf(stderr, "toString() output does not parse:\n%s\n---\n%s\n", written.c_str(), e.what());
    }
    std::abort();
}
