// Text edits (setInText, addInText, removeInText): only the edited entry's
// text changes, comments, directives and layout stay byte for byte; entries
// defined in included files get overrides (set) or an error (remove); every
// edit is read back and checked.
#include "dictionary/dictionaryTextEdit.H"
#include "dictionaryTestSupport.H"
#include <gtest/gtest.h>

using namespace sph;
using namespace sph::test;

namespace
{
// A case file with a header, an #includeEtc, comments, $var and #eval uses.
struct CaseFile
{
    TempDir dir;
    std::string etc = dir.path() + "/etc";
    std::string path;
    std::string text = "FoamFile\n{\n    object p;\n}\n"
                       "#includeEtc \"caseDicts/defaults\"   // the suite's defaults\n"
                       "E       5;\n"
                       "dp      0.01;   // resolution [m]\n"
                       "h       #eval{ 2 * $dp };\n"
                       "w       $dp;\n"
                       "g       (0 0 -9.81);\n"
                       "/* the solids */\n"
                       "solids\n"
                       "{\n"
                       "    plate\n"
                       "    {\n"
                       "        E   1e9;    // Young's modulus\n"
                       "        nu  0.3;\n"
                       "    }\n"
                       "}\n"
                       "b { x 1; y 2; }\n";
    CaseFile()
    {
        dir.write("etc/caseDicts/defaults", "kernel wendlandC2;\n");
        path = dir.write("p", text);
    }
    // text with the first occurrence of from replaced by to (which must exist)
    std::string with(const std::string& from, const std::string& to) const
    {
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.substr(0, at) + to + text.substr(at + from.size());
    }
    Dictionary read(const std::string& edited) const { return Dictionary::parseString(edited, path, etc); }
};
}

TEST(DictionaryTextEdit, setScalarKeepsCommentsDirectivesAndVariableUses)
{
    const CaseFile c;
    const TextEdit e = setInText(c.path, c.text, "dp", "0.02", c.etc);
    EXPECT_EQ(e.text, c.with("dp      0.01;   // resolution [m]", "dp      0.02;   // resolution [m]"));
    ASSERT_EQ(e.notes.size(), 1u);
    EXPECT_EQ(e.notes[0], "note: entries using 'dp' changed with it: h w");
    const Dictionary d = c.read(e.text);
    EXPECT_EQ(d.getScalar("dp"), 0.02);
    EXPECT_EQ(d.getScalar("h"), 0.04);
    EXPECT_EQ(d.getWord("kernel"), "wendlandC2");
}

TEST(DictionaryTextEdit, setInsideASubDictionaryEditsOnlyThatEntry)
{
    const CaseFile c;
    const TextEdit e = setInText(c.path, c.text, "solids/plate/E", "2e9", c.etc);
    EXPECT_EQ(e.text, c.with("E   1e9;    // Young's", "E   2e9;    // Young's"));
    EXPECT_TRUE(e.notes.empty());
    EXPECT_EQ(c.read(e.text).getScalar("E"), 5);
}

TEST(DictionaryTextEdit, setVectorListAndBlockValues)
{
    const CaseFile c;
    EXPECT_EQ(setInText(c.path, c.text, "g", " (0 0 -10) ", c.etc).text,
              c.with("(0 0 -9.81)", "(0 0 -10)"));
    // a $variable use is value text like any other
    EXPECT_EQ(setInText(c.path, c.text, "w", "0.5", c.etc).text, c.with("w       $dp;", "w       0.5;"));
    // a value for a block gains the ';', a block for a value replaces it
    EXPECT_EQ(setInText(c.path, c.text, "b", "3", c.etc).text, c.with("b { x 1; y 2; }", "b 3;"));
    EXPECT_EQ(setInText(c.path, c.text, "E", "{ a 1; }", c.etc).text, c.with("E       5;", "E       { a 1; }"));
}

TEST(DictionaryTextEdit, setOfAnAbsentEntryAddsItAtTheEndOfItsScope)
{
    const CaseFile c;
    EXPECT_EQ(setInText(c.path, c.text, "rho", "1000", c.etc).text, c.text + "rho 1000;\n");
    EXPECT_EQ(setInText(c.path, c.text, "solids/plate/rho", "2500", c.etc).text,
              c.with("        nu  0.3;\n", "        nu  0.3;\n        rho 2500;\n"));
    EXPECT_EQ(setInText(c.path, c.text, "solids/beam/shape/r", "0.1", c.etc).text,
              c.with("        nu  0.3;\n    }\n",
                     "        nu  0.3;\n    }\n    beam\n    {\n        shape\n        {\n"
                     "            r 0.1;\n        }\n    }\n"));
    EXPECT_EQ(setInText(c.path, c.text, "fluid/water/rho", "1000", c.etc).text,
              c.text + "fluid\n{\n    water\n    {\n        rho 1000;\n    }\n}\n");
    // a block on one line gets the entry inline; a file without a last newline gets one
    EXPECT_EQ(setInText(c.path, c.text, "b/z", "3", c.etc).text, c.with("y 2; }", "y 2; z 3; }"));
    EXPECT_EQ(setInText(c.path, "a 1;", "c", "2", c.etc).text, "a 1;\nc 2;\n");
    EXPECT_EQ(setInText(c.path, c.text, "FoamFile/note", "hi", c.etc).text,
              c.with("    object p;\n", "    object p;\n    note hi;\n"));
}

TEST(DictionaryTextEdit, subDictionaryIndentationFollowsTheScope)
{
    const CaseFile c;
    const std::string tabs = "a\n{\n\tb\n\t{\n\t\tx 1;\n\t}\n}\n";
    EXPECT_EQ(setInText(c.path, tabs, "a/b/y", "2", c.etc).text, "a\n{\n\tb\n\t{\n\t\tx 1;\n\t\ty 2;\n\t}\n}\n");
    EXPECT_EQ(setInText(c.path, "a\n{\n}\n", "a/y", "2", c.etc).text, "a\n{\n    y 2;\n}\n");
}

TEST(DictionaryTextEdit, addAddsAndRefusesAnExistingEntry)
{
    const CaseFile c;
    EXPECT_EQ(addInText(c.path, c.text, "solids/plate/rho", "2500", c.etc).text,
              setInText(c.path, c.text, "solids/plate/rho", "2500", c.etc).text);
    const FatalError e = errorOf([&] { addInText(c.path, c.text, "solids/plate/E", "1", c.etc); });
    EXPECT_EQ(e.title(), "Entry exists");
    EXPECT_EQ(e.where().str(), c.path + ":16");
}

TEST(DictionaryTextEdit, removeDeletesTheEntryLinesOrSpan)
{
    const CaseFile c;
    EXPECT_EQ(removeInText(c.path, c.text, "solids/plate/E", c.etc).text,
              c.with("        E   1e9;    // Young's modulus\n", ""));
    EXPECT_EQ(removeInText(c.path, c.text, "b/x", c.etc).text, c.with("b { x 1; y 2; }", "b { y 2; }"));
    EXPECT_EQ(removeInText(c.path, c.text, "solids", c.etc).text,
              c.with("solids\n{\n    plate\n    {\n        E   1e9;    // Young's modulus\n        nu  0.3;\n"
                     "    }\n}\n",
                     ""));
    // both definitions in the file go, so no earlier one shows again
    EXPECT_EQ(removeInText(c.path, "a 1;\nb 2;\na 3;\n", "a", c.etc).text, "b 2;\n");
    EXPECT_EQ(errorOf([&] { removeInText(c.path, c.text, "nothere", c.etc); }).title(), "Missing keyword");
}

TEST(DictionaryTextEdit, entriesOfIncludedFilesGetOverridesOrAnError)
{
    TempDir dir;
    dir.write("common", "dp 0.5;\nsolid\n{\n    E 1e9;\n}\n");
    const std::string text = "#include \"common\"\nsolid\n{\n    nu 0.3;\n}\nend 1;\n";
    const std::string path = dir.write("p", text);
    TextEdit e = setInText(path, text, "dp", "0.7");
    EXPECT_EQ(e.text, text + "dp 0.7;\n");
    ASSERT_EQ(e.notes.size(), 1u);
    EXPECT_EQ(e.notes[0], "note: 'dp' is defined at " + dir.path() + "/common:1; appended an overriding entry to " +
                              path + " at line 7");
    e = setInText(path, text, "solid/E", "2e9");
    EXPECT_EQ(e.text, "#include \"common\"\nsolid\n{\n    nu 0.3;\n    E 2e9;\n}\nend 1;\n");
    EXPECT_EQ(Dictionary::parseString(e.text, path).subDict("solid").keys(), (std::vector<std::string>{"E", "nu"}));

    FatalError err = errorOf([&] { removeInText(path, text, "dp"); });
    EXPECT_EQ(err.title(), "Cannot remove");
    EXPECT_TRUE(contains(err.message(), "it is defined at " + dir.path() + "/common:1, not written in " + path))
        << err.message();
    EXPECT_EQ(err.where().str(), dir.path() + "/common:1");
    err = errorOf([&] { removeInText(path, text, "solid/E"); });
    EXPECT_EQ(err.where().str(), dir.path() + "/common:4");
}

TEST(DictionaryTextEdit, splicedEntriesAreOverriddenNotEditedAtTheirSource)
{
    const CaseFile c;
    const std::string text = "a { x 1; }\nb { $a; }\n";
    const TextEdit e = setInText(c.path, text, "b/x", "2", c.etc);
    EXPECT_EQ(e.text, "a { x 1; }\nb { $a; x 2; }\n");
    ASSERT_EQ(e.notes.size(), 1u);
    EXPECT_TRUE(contains(e.notes[0], "a $variable copy (or splice) of the entry at " + c.path + ":1")) << e.notes[0];
    EXPECT_EQ(errorOf([&] { removeInText(c.path, text, "b/x", c.etc); }).title(), "Cannot remove");
}

TEST(DictionaryTextEdit, anEditThatDoesNotReadBackIsRefused)
{
    const CaseFile c;
    // the comment would swallow the ';' in the text, so neither place works
    FatalError e = errorOf([&] { setInText(c.path, c.text, "dp", "1 // one", c.etc); });
    EXPECT_EQ(e.title(), "Edit check failed");
    EXPECT_TRUE(contains(e.message(), "the file is left unchanged")) << e.message();
    // removing an entry others use leaves them undefined
    e = errorOf([&] { removeInText(c.path, c.text, "dp", c.etc); });
    EXPECT_EQ(e.title(), "Edit check failed");
    EXPECT_TRUE(contains(e.message(), "Undefined variable")) << e.message();
    // a $variable that reads differently in place falls back to an override
    const TextEdit t = setInText(c.path, "x 1;\nv 0;\nx 2;\n", "v", "$x", c.etc);
    EXPECT_EQ(t.text, "x 1;\nv 0;\nx 2;\nv $x;\n");
    EXPECT_EQ(Dictionary::parseString(t.text).getScalar("v"), 2);
}

TEST(DictionaryTextEdit, tutorialBlockParticlesDictKeepsEverythingButTheEditedLine)
{
    const std::string path = SPH_SOURCE_DIR "/tutorials/damBreak3D/system/blockParticlesDict";
    const std::string text = readText(path);
    const TextEdit e = setInText(path, text, "dp", "0.0014");
    EXPECT_EQ(e.text, [&] {
        std::string t = text;
        const std::size_t at = t.find("dp      0.0029;");
        EXPECT_NE(at, std::string::npos);
        return t.replace(at, 15, "dp      0.0014;");
    }());
    const Dictionary before = Dictionary::parseString(text, path), after = Dictionary::parseString(e.text, path);
    EXPECT_EQ(after.getScalar("dp"), 0.0014);
    EXPECT_EQ(after.keys(), before.keys());  // #remove still removes the geometry parameters
    EXPECT_EQ(after.subDict("domain").toString(), before.subDict("domain").toString());  // #eval still works
}

// A variable the file drops again with #remove (the tutorials' geometry
// parameters) is set where the file defines it: the entries above the
// #remove follow it, the #remove stays, the variable stays dropped
TEST(DictionaryTextEdit, setOfAVariableDroppedByRemoveChangesItWhereItIsDefined)
{
    const CaseFile c;
    const std::string text = "W 0.05;   // width\ndp 0.01;\nbox ($W $dp 1);\n\n#remove (W other)\n";
    const TextEdit e = setInText(c.path, text, "W", "0.02", c.etc);
    EXPECT_EQ(e.text, "W 0.02;   // width\ndp 0.01;\nbox ($W $dp 1);\n\n#remove (W other)\n");
    const Dictionary after = Dictionary::parseString(e.text, c.path);
    EXPECT_EQ(after.lookupScoped("W"), nullptr);
    EXPECT_EQ(after.getVector("box")[0], 0.02);
    ASSERT_EQ(e.notes.size(), 1u);
    EXPECT_TRUE(contains(e.notes[0], "box")) << e.notes[0];
    // the single-name form, and a variable used inside #eval
    EXPECT_EQ(setInText(c.path, "W 0.05;\nx #eval{ 2 * $W };\n#remove W\n", "W", "0.5", c.etc).text,
              "W 0.5;\nx #eval{ 2 * $W };\n#remove W\n");
    // not defined in this file (only named by the #remove): an error at the #remove
    FatalError err = errorOf([&] { setInText(c.path, "dp 0.01;\n\n#remove (W dp)\n", "W", "0.02", c.etc); });
    EXPECT_EQ(err.title(), "Cannot set");
    EXPECT_TRUE(contains(err.message(), "dropped by the #remove at " + c.path + ":3")) << err.message();
    EXPECT_EQ(err.where().firstLine, 3);
    // an entry that is not removed, and a new one, are set as before
    EXPECT_EQ(setInText(c.path, text, "dp", "0.02", c.etc).text,
              "W 0.05;   // width\ndp 0.02;\nbox ($W $dp 1);\n\n#remove (W other)\n");
    EXPECT_TRUE(contains(setInText(c.path, text, "Wide", "1", c.etc).text, "Wide"));
}
