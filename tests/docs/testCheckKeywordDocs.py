#!/usr/bin/python3
# Self test of checkKeywordDocs.py: it fails when a reader gains an undocumented keyword.
"""Runs tests/docs/checkKeywordDocs.py on small fake trees and on a copy of the real
solvers/ and docs/user/, and checks that it passes when every keyword is documented and
fails, naming the keyword and where it is read, when one is not."""

import os
import shutil
import subprocess
import sys
import tempfile
import textwrap
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
CHECKER = os.path.join(HERE, "checkKeywordDocs.py")

FAKE_READER = textwrap.dedent('''\
    // A fake reader: a keyword list over several lines, a non-literal item, reads.
    #include "dictionary.H"
    void readFake(const dictionary& dict, const word& model)
    {
        dpmDictionary::checkKeywords
        (
            dict,
            {"alphaKey", "betaKey",
             model + "Coeffs"}
        );
        const scalar g = dict.getOrDefault<scalar>("gammaKey", 1);
        const word w = dict.get<word>("deltaKey");
        wordList allowed({"epsilonKey"});
        allowed.append({"zetaKey"});
        checkKeywords(dict.subDict("etaKey"), allowed);
        // dict.found("commentedKey") is a comment and must not count
        /* dict.get<scalar>("blockCommentKey") neither */
        const auto v = state.get("coupling.statistics");     // not a dictionary read
        const auto u = dict.found("U.*");                     // not an identifier
    }
    ''')

FAKE_LIBRARY = textwrap.dedent('''\
    // dpmLib side: only keyword lists count (no OpenFOAM dictionaries here).
    void create(const Coefficients& coeffs, const Reader& r)
    {
        checkCoefficientNames("FakeLaw", coeffs, {"kappaKey"});
        r.found("notAKeyword");
    }
    ''')

DOCS = textwrap.dedent('''\
    # Fake keywords

    | Keyword | Meaning |
    |---|---|
    | `alphaKey` | a |
    | `betaKey 2;` | b (a span that starts with the keyword counts) |
    | `<model>Coeffs` | the pattern |
    | `gammaKey` | g |
    | `deltaKey` | d |
    | `epsilonKey`, `zetaKey`, `etaKey` | resolved list and sub-dictionary |
    | `kappaKey` | a drag coefficient |
    ''')


def run(*args):
    p = subprocess.run([sys.executable, CHECKER, *args], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


class FakeTree(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.src = os.path.join(self.tmp, "solvers")
        self.lib = os.path.join(self.tmp, "dpmLib", "src")
        self.docs = os.path.join(self.tmp, "docs", "user")
        write(os.path.join(self.src, "app", "fakeReader.C"), FAKE_READER)
        write(os.path.join(self.lib, "drag", "fakeLaw.cpp"), FAKE_LIBRARY)
        write(os.path.join(self.docs, "keywords.md"), DOCS)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_all_documented_passes(self):
        rc, out = run(self.src, self.lib, self.docs)
        self.assertEqual(rc, 0, out)
        self.assertIn("all 8 keywords (and 1 patterns)", out)

    def test_comments_state_entries_and_library_reads_are_ignored(self):
        rc, out = run("--list", self.src, self.lib, self.docs)
        self.assertEqual(rc, 0, out)
        for name in ("commentedKey", "blockCommentKey", "coupling.statistics", "U.*", "notAKeyword", "FakeLaw"):
            self.assertNotIn(name, out)

    def test_new_keyword_in_a_moved_file_fails(self):
        # a reader in a new subfolder gains a keyword the docs do not have
        write(os.path.join(self.src, "app", "coupling", "inlet", "newReader.H"),
              'void f(const dictionary& d)\n{\n    d.getOrDefault<scalar>("thetaKey", 0);\n}\n')
        rc, out = run(self.src, self.lib, self.docs)
        self.assertEqual(rc, 1, out)
        self.assertIn("undocumented keyword `thetaKey`", out)
        self.assertIn(os.path.join("solvers", "app", "coupling", "inlet", "newReader.H") + ":3", out)

    def test_new_keyword_in_a_keyword_list_fails(self):
        with open(os.path.join(self.src, "app", "fakeReader.C")) as f:
            text = f.read()
        write(os.path.join(self.src, "app", "fakeReader.C"), text.replace('"betaKey",', '"betaKey", "iotaKey",'))
        rc, out = run(self.src, self.lib, self.docs)
        self.assertEqual(rc, 1, out)
        self.assertIn("undocumented keyword `iotaKey`", out)
        self.assertIn("fakeReader.C:5", out)

    def test_new_drag_coefficient_fails(self):
        write(os.path.join(self.lib, "drag", "otherLaw.cpp"),
              'void g(const C& c)\n{\n    checkCoefficientNames("Other", c, {"lambdaKey"});\n}\n')
        rc, out = run(self.src, self.lib, self.docs)
        self.assertEqual(rc, 1, out)
        self.assertIn("undocumented keyword `lambdaKey`", out)

    def test_keyword_only_in_a_code_block_fails(self):
        write(os.path.join(self.docs, "keywords.md"),
              DOCS.replace("| `gammaKey` | g |\n", "") + "\n```\ngammaKey 1;  // `gammaKey`\n```\n")
        rc, out = run(self.src, self.lib, self.docs)
        self.assertEqual(rc, 1, out)
        self.assertIn("undocumented keyword `gammaKey`", out)

    def test_undocumented_pattern_fails(self):
        write(os.path.join(self.docs, "keywords.md"), DOCS.replace("| `<model>Coeffs` | the pattern |\n", ""))
        rc, out = run(self.src, self.lib, self.docs)
        self.assertEqual(rc, 1, out)
        self.assertIn("undocumented keyword `<x>Coeffs`", out)

    def test_nothing_to_check_fails(self):
        empty = os.path.join(self.tmp, "empty")
        os.makedirs(empty)
        rc, out = run(empty, self.docs)
        self.assertEqual(rc, 1, out)
        self.assertIn("nothing to check", out)

    def test_stale_entries_are_warnings(self):
        write(os.path.join(self.docs, "more.md"), "| Keyword | x |\n|---|---|\n| `oldKey` | gone |\n")
        rc, out = run("--stale", self.src, self.lib, self.docs)
        self.assertEqual(rc, 0, out)
        self.assertIn("warning: more.md documents `oldKey`", out)


class RealTree(unittest.TestCase):
    """The real readers and docs, copied; then a fake solver file with a new keyword."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        ignore = shutil.ignore_patterns("lnInclude", "linux64*", "*.o", "*.dep")
        self.src = shutil.copytree(os.path.join(REPO, "solvers"), os.path.join(self.tmp, "solvers"), ignore=ignore)
        self.lib = shutil.copytree(os.path.join(REPO, "dpmLib", "src"), os.path.join(self.tmp, "dpmLib", "src"))
        self.docs = shutil.copytree(os.path.join(REPO, "docs", "user"), os.path.join(self.tmp, "docs", "user"))

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_real_tree_passes_and_fails_with_a_new_keyword(self):
        rc, out = run(self.src, self.lib, self.docs)
        self.assertEqual(rc, 0, out)
        fake = os.path.join(self.src, "hardSphereFoam", "fakeFeature", "fakeFeature.C")
        write(fake, textwrap.dedent('''\
            // A new feature whose reader accepts a keyword nobody documented.
            void readFakeFeature(const dictionary& dict)
            {
                dpmDictionary::checkKeywords(dict, {"patch", "undocumentedFakeKeyword"});
                const scalar x = dict.getOrDefault<scalar>("undocumentedFakeKeyword", 1);
            }
            '''))
        rc, out = run(self.src, self.lib, self.docs)
        self.assertEqual(rc, 1, out)
        self.assertIn("undocumented keyword `undocumentedFakeKeyword`", out)
        self.assertIn(os.path.join("hardSphereFoam", "fakeFeature", "fakeFeature.C") + ":4", out)
        self.assertNotIn("undocumented keyword `patch`", out)
        with open(os.path.join(self.docs, "dpmProperties.md"), "a") as f:
            f.write("\n| Keyword | Meaning |\n|---|---|\n| `undocumentedFakeKeyword` | now documented |\n")
        rc, out = run(self.src, self.lib, self.docs)
        self.assertEqual(rc, 0, out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
