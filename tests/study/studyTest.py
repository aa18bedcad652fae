#!/usr/bin/env python3
"""Tests of bin/sphStudy: the Pareto front and the parsing of sphDictionary's
output on fixed inputs, and studies of cases/damBreakTiny run with the
executables of $SPH_BUILD_DIR/bin (set by tests/study/CMakeLists.txt).

    python3 studyTest.py [-v] [ParetoFront|DictionaryText|StudyRuns|BadStudies|ShippedStudies]
"""
import csv
import importlib.machinery
import importlib.util
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
SCRIPT = os.path.join(SOURCE, "bin", "sphStudy")
CASE = os.path.join(HERE, "cases", "damBreakTiny")
BUILD = os.environ.get("SPH_BUILD_DIR", os.path.join(SOURCE, "build"))

loader = importlib.machinery.SourceFileLoader("sphStudy", SCRIPT)
spec = importlib.util.spec_from_loader("sphStudy", loader)
sphStudy = importlib.util.module_from_spec(spec)
loader.exec_module(sphStudy)


def run_study(*args):
    """(exit code, stdout, stderr) of sphStudy args."""
    p = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True,
                       env=dict(os.environ, SPH_BUILD_DIR=BUILD))
    return p.returncode, p.stdout, p.stderr


def dictionary_value(path, entry):
    p = subprocess.run([os.path.join(BUILD, "bin", "sphDictionary"), path, "-entry", entry, "-value"],
                       capture_output=True, text=True, check=True)
    return p.stdout.strip()


class ParetoFront(unittest.TestCase):
    def test_dominatedPointsAreLeftOut(self):
        # (cost, error): 2 beats 3 in both, 1 and 2 trade off, 4 is the cheapest
        points = [(10, 0.5), (20, 0.2), (30, 0.3), (5, 0.9), (40, 0.1)]
        self.assertEqual(sphStudy.pareto_front(points), [0, 1, 3, 4])

    def test_equalInOneAndWorseInTheOtherIsDominated(self):
        self.assertEqual(sphStudy.pareto_front([(1, 2), (1, 3), (2, 2)]), [0])

    def test_identicalPointsBothStay(self):
        self.assertEqual(sphStudy.pareto_front([(1, 1), (1, 1), (2, 2)]), [0, 1])

    def test_oneBestPointDominatesAll(self):
        self.assertEqual(sphStudy.pareto_front([(3, 3), (1, 1), (2, 5), (1, 4)]), [1])
        self.assertEqual(sphStudy.pareto_front([]), [])

    def test_tradeoffUsesTheAbsoluteErrorAndSkipsRowsWithoutValues(self):
        rows = [{"wall_s": "1", "e": "-0.5"},   # |e| 0.5
                {"wall_s": "2", "e": "0.4"},
                {"wall_s": "3", "e": "0.45"},   # beaten by row 1
                {"wall_s": "", "e": "0.1"},     # a failed run: no cost
                {"wall_s": "4", "e": "nan"},
                {"wall_s": "0.5"}]
        points, front = sphStudy.tradeoff(rows, "e", "wall_s")
        self.assertEqual(points, [(0, 1.0, 0.5), (1, 2.0, 0.4), (2, 3.0, 0.45)])
        self.assertEqual(front, [0, 1])


class DictionaryText(unittest.TestCase):
    def test_listItemsKeepVectorsAndStrings(self):
        self.assertEqual(sphStudy.list_items('(0.005 (0 0 -9.81) word "a b" 3)'),
                         ["0.005", "(0 0 -9.81)", "word", '"a b"', "3"])
        self.assertEqual(sphStudy.list_items("()"), [])
        with self.assertRaises(ValueError):
            sphStudy.list_items("0.005")

    def test_blockValuesWithSlashesAndSubDictionaries(self):
        block = ("{\n"
                 "    system/blockParticlesDict/dp 0.005;\n"
                 "    dp              (0 0 1);\n"
                 "    system/blockParticlesDict/fluid\n"
                 "    {\n"
                 "        max             (1 1 1);\n"
                 "    }\n"
                 "}")
        keys = ["system/blockParticlesDict/dp", "dp", "system/blockParticlesDict/fluid"]
        self.assertEqual(sphStudy.block_values(block, keys), {
            "system/blockParticlesDict/dp": "0.005", "dp": "(0 0 1)",
            "system/blockParticlesDict/fluid": "{\n    max             (1 1 1);\n}"})


class Scratch(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="sphStudyTest-")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def study_dict(self, text):
        path = os.path.join(self.dir, "studyDict")
        with open(path, "w") as f:
            f.write("FoamFile { format ascii; class dictionary; object studyDict; }\n" + text + "\n")
        return path


class StudyRuns(Scratch):
    def test_sweepAndAFailedRun(self):
        output = os.path.join(self.dir, "out")
        rc, out, err = run_study(CASE, os.path.join(CASE, "system", "studyDict"), "-output", output, "-device", "cpu")
        self.assertEqual(rc, 0, out + err)
        with open(os.path.join(output, "study.csv")) as f:
            rows = {r["run"]: r for r in csv.DictReader(f)}
        self.assertEqual(sorted(rows), ["dp0.025_hOverDp1.3", "dp0.02_hOverDp1.3", "unstable"])
        coarse, fine, unstable = rows["dp0.025_hOverDp1.3"], rows["dp0.02_hOverDp1.3"], rows["unstable"]

        # the set values reached the runs: the dictionaries, and the particle counts
        self.assertEqual(dictionary_value(os.path.join(output, "dp0.02_hOverDp1.3/system/blockParticlesDict"), "dp"),
                         "0.02")
        self.assertEqual(dictionary_value(os.path.join(output, "unstable/system/controlDict"), "deltaT"), "0.01")
        self.assertEqual(dictionary_value(os.path.join(CASE, "system/controlDict"), "deltaT"), "2e-4")  # untouched
        # 4^3 water + the tank's walls at dp 0.025; 5^3 + walls at 0.02
        self.assertEqual(int(coarse["particles"]), 560)
        self.assertEqual(int(fine["particles"]), 960)
        for r in (coarse, fine):
            self.assertEqual(r["status"], "ok")
            self.assertEqual(r["error"], "")
            self.assertEqual(int(r["steps"]), 20)  # 0.004 s at deltaT 2e-4
            self.assertEqual(int(r["particle_steps"]), 20 * int(r["particles"]))
            self.assertGreater(float(r["particle_steps_per_s"]), 0)
            self.assertGreater(float(r["wall_s"]), float(r["solver_s"]))
            self.assertEqual(r["backend"], "cpu")
            self.assertIn("OpenMP", r["card"])
            self.assertNotEqual(r["host"], "")
            self.assertGreater(float(r["device_MiB"]), 0)
            self.assertEqual(r["system/sphSchemes/hOverDp"], "1.3")
            # the front stays within a particle row of the reference x = 0.1
            self.assertGreater(float(r["front.rms"]), 0)
            self.assertLess(float(r["front.rms"]), float(r["system/blockParticlesDict/dp"]))
            self.assertEqual(r["front.n"], "3")
        self.assertEqual(coarse["system/blockParticlesDict/dp"], "0.025")

        # deltaT 0.01 is above the acoustic limit: the solver refuses, the study goes on
        self.assertEqual(unstable["status"], "failed")
        self.assertTrue(unstable["error"].startswith("sphFsiFoam: Unstable time step: deltaT 0.01 is above the "
                                                     "acoustic stability limit"), unstable["error"])
        self.assertEqual(unstable["steps"], "")
        self.assertEqual(unstable["front.rms"], "")
        self.assertEqual(unstable["system/controlDict/deltaT"], "0.01")

        with open(os.path.join(output, "study.md")) as f:
            md = f.read()
        self.assertIn("| dp0.02_hOverDp1.3 | ok | dp 0.02, hOverDp 1.3 | 960 | 20 |", md)
        self.assertIn("| unstable | failed: sphFsiFoam: Unstable time step", md)
        # both sweep runs trade accuracy for cost here (the finer is closer to x = 0.1)
        self.assertLess(float(fine["front.rms"]), float(coarse["front.rms"]))
        self.assertIn("Pareto front of |front.rms| against particle_steps (no other run has both lower or equal, "
                      "one lower): dp0.025_hOverDp1.3, dp0.02_hOverDp1.3.", md)
        if shutil.which("gnuplot"):
            with open(os.path.join(output, "tradeoff.png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

        # -report: the same runs tabulated against another cost, nothing run again
        csv_before = open(os.path.join(output, "study.csv")).read()
        rc, out, err = run_study(CASE, os.path.join(CASE, "system", "studyDict"), "-output", output, "-report",
                                 "-cost", "steps")
        self.assertEqual(rc, 0, out + err)
        self.assertNotIn("dp0.02_hOverDp1.3 ", out)  # no run line
        self.assertEqual(open(os.path.join(output, "study.csv")).read(), csv_before)
        with open(os.path.join(output, "study.md")) as f:
            md = f.read()
        # both ran 20 steps: the finer one dominates
        self.assertIn("Pareto front of |front.rms| against steps (no other run has both lower or equal, "
                      "one lower): dp0.02_hOverDp1.3.", md)
        # -report -runs: only the named rows of the same study.csv
        rc, out, err = run_study(CASE, os.path.join(CASE, "system", "studyDict"), "-output", output, "-report",
                                 "-runs", "dp0.02_hOverDp1.3")
        self.assertEqual(rc, 0, out + err)
        with open(os.path.join(output, "study.md")) as f:
            md = f.read()
        self.assertIn("| dp0.02_hOverDp1.3 |", md)
        self.assertNotIn("| dp0.025_hOverDp1.3 |", md)
        rc, out, err = run_study(CASE, os.path.join(CASE, "system", "studyDict"), "-output",
                                 os.path.join(self.dir, "none"), "-report")
        self.assertEqual(rc, 1)
        self.assertIn("-report: no ", err)

    def test_listChecksAndRunsNothing(self):
        path = self.study_dict('common { "system/controlDict/endTime" 0.002; }\n'
                               'runs { base { } }\n'
                               'sweep { "system/blockParticlesDict/dp" (0.025 0.02); '
                               '"constant/physicalProperties/gravity" ((0 0 -9.81) (0 0 -1)); }')
        rc, out, err = run_study(CASE, path, "-list", "-output", os.path.join(self.dir, "out"))
        self.assertEqual(rc, 0, err)
        self.assertEqual(out.splitlines(), [
            "base  system/controlDict/endTime 0.002",
            "dp0.025_gravity0,0,-9.81  system/controlDict/endTime 0.002, system/blockParticlesDict/dp 0.025, "
            "constant/physicalProperties/gravity (0 0 -9.81)",
            "dp0.025_gravity0,0,-1  system/controlDict/endTime 0.002, system/blockParticlesDict/dp 0.025, "
            "constant/physicalProperties/gravity (0 0 -1)",
            "dp0.02_gravity0,0,-9.81  system/controlDict/endTime 0.002, system/blockParticlesDict/dp 0.02, "
            "constant/physicalProperties/gravity (0 0 -9.81)",
            "dp0.02_gravity0,0,-1  system/controlDict/endTime 0.002, system/blockParticlesDict/dp 0.02, "
            "constant/physicalProperties/gravity (0 0 -1)"])
        self.assertFalse(os.path.exists(os.path.join(self.dir, "out")))

    def test_runsPicksSomeRunsInTheDictionarysOrder(self):
        path = self.study_dict('runs { a { } b { "system/blockParticlesDict/dp" 0.02; } c { } }')
        rc, out, err = run_study(CASE, path, "-list", "-runs", "c,b")
        self.assertEqual(rc, 0, err)
        self.assertEqual(out.splitlines(), ["b  system/blockParticlesDict/dp 0.02", "c  (case as is)"])
        rc, _, err = run_study(CASE, path, "-list", "-runs", "b,d")
        self.assertEqual(rc, 1)
        self.assertIn("-runs b,d: no run called 'd'; the runs of %s: a b c" % path, err)

    def test_aCommandOfTheStudyRunsInTheRunFolder(self):
        # a command instead of the default pipeline; -device reaches it as SPH_DEVICE
        path = self.study_dict('runs { a { "system/controlDict/endTime" 0.002; } }\n'
                               'command "echo device=$SPH_DEVICE > device.txt; sphDictionary system/controlDict '
                               '-entry endTime -value > endTime.txt";')
        output = os.path.join(self.dir, "out")
        rc, out, err = run_study(CASE, path, "-output", output, "-device", "gpu")
        self.assertEqual(rc, 0, out + err)
        with open(os.path.join(output, "a", "device.txt")) as f:
            self.assertEqual(f.read(), "device=gpu\n")
        with open(os.path.join(output, "a", "endTime.txt")) as f:
            self.assertEqual(f.read(), "0.002\n")
        with open(os.path.join(output, "study.csv")) as f:
            (row,) = list(csv.DictReader(f))
        self.assertEqual(row["status"], "ok")
        self.assertEqual(row["particles"], "")  # no solver log: nothing to read
        with open(os.path.join(output, "study.md")) as f:
            self.assertIn("No metric column: no trade-off.", f.read())

    def test_aStudyStoppedPartWayKeepsTheRunsItFinished(self):
        # as a device call's time limit stops it: the first run ends at once,
        # the second hangs until sphStudy is killed; study.csv holds the first
        path = self.study_dict('runs { a { "system/controlDict/endTime" 0.002; } '
                               'b { "system/controlDict/endTime" 0.004; } }\n'
                               'command "[ $(basename $PWD) = b ] && sleep 60; true";')
        output = os.path.join(self.dir, "out")
        p = subprocess.Popen([sys.executable, SCRIPT, CASE, path, "-output", output],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                             env=dict(os.environ, SPH_BUILD_DIR=BUILD), start_new_session=True)
        csv_path = os.path.join(output, "study.csv")
        try:
            for _ in range(200):
                if os.path.isfile(csv_path):
                    break
                time.sleep(0.1)
        finally:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
        with open(csv_path) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([(r["run"], r["status"]) for r in rows], [("a", "ok")])

    def test_aVariableThatRemoveDropsIsSetWhereItIsDefined(self):
        # a geometry parameter (as the tutorials' W): the entries that use it follow
        case = os.path.join(self.dir, "case")
        shutil.copytree(CASE, case)
        blocks = os.path.join(case, "system", "blockParticlesDict")
        with open(blocks) as f:
            text = f.read()
        text = text.replace("dp      0.025;", "dp      0.025;\nside    0.1;    // the column's length").replace(
            "max (0.1 0.1 0.1);", "max ($side 0.1 0.1);") + "\n#remove side\n"
        with open(blocks, "w") as f:
            f.write(text)
        path = self.study_dict('runs { short { "system/blockParticlesDict/side" 0.05; } }\n'
                               'command "sphDictionary system/blockParticlesDict -entry fluid/column/max -value > max.txt";')
        output = os.path.join(self.dir, "out")
        rc, out, err = run_study(case, path, "-output", output)
        self.assertEqual(rc, 0, out + err)
        with open(os.path.join(output, "short", "max.txt")) as f:
            self.assertEqual(f.read(), "(0.05 0.1 0.1)\n")
        self.assertEqual(dictionary_value(blocks, "fluid/column/max"), "(0.1 0.1 0.1)")  # the case is untouched


class BadStudies(Scratch):
    def assertStops(self, study, message, *options):
        output = os.path.join(self.dir, "out")
        rc, out, err = run_study(CASE, self.study_dict(study), "-output", output, *options)
        self.assertEqual(rc, 1, out + err)
        self.assertIn(message, err)
        self.assertFalse(os.path.exists(output), "a bad study must stop before it runs anything")

    def test_unknownEntry(self):
        self.assertStops('runs { ok { "system/controlDict/endTime" 0.002; } bad { "system/controlDict/deltaTT" 1e-4; } }',
                         "setting 'system/controlDict/deltaTT' of %s: no entry 'deltaTT' in %s/system/controlDict"
                         % (os.path.join(self.dir, "studyDict"), CASE))
        self.assertStops('sweep { "system/sphSchemes/fluid/tipe" (a b); }', "did you mean 'type'?")

    def test_unknownFile(self):
        self.assertStops('runs { a { "system/controlDct/deltaT" 1e-4; } }',
                         "has no file or folder 'system/controlDct'; did you mean 'controlDict'?")
        self.assertStops('runs { a { "system/controlDict" 1e-4; } }',
                         "expected <file relative to the case>/<entry>")

    def test_badStructure(self):
        self.assertStops('runz { }', "unknown keyword 'runz'")
        self.assertStops('metric front.rms;', "has no runs")
        self.assertStops('sweep { "system/blockParticlesDict/dp" 0.02; }', "expected a list of values")
        self.assertStops('runs { a 1; }', "'runs/a' in %s must be a dictionary" % os.path.join(self.dir, "studyDict"))
        self.assertStops('runs { "a/b" { } }', "run name 'a/b'")
        self.assertStops('runs { dp0.02 { } } sweep { "system/blockParticlesDict/dp" (0.02); }',
                         "two runs are called 'dp0.02'")

    def test_badCommandLine(self):
        self.assertStops('runs { a { } }', "-device tpu: expected auto, cpu or gpu", "-device", "tpu")
        self.assertStops('runs { a { } }', "unknown option -devise; did you mean -device?", "-devise", "cpu")
        rc, _, err = run_study(CASE)
        self.assertEqual(rc, 1)
        self.assertIn("usage: sphStudy <case-dir> <study-dict>", err)
        rc, _, err = run_study(HERE, os.path.join(CASE, "system", "studyDict"))
        self.assertEqual(rc, 1)
        self.assertIn("is not a case: it has no system/ folder", err)
        rc, _, err = run_study(CASE, os.path.join(CASE, "system", "studyDict"), "-output",
                               os.path.join(CASE, "study"))
        self.assertEqual(rc, 1)
        self.assertIn("lies inside the case", err)

    def test_helpIsTheHeader(self):
        rc, out, _ = run_study("-help")
        self.assertEqual(rc, 0)
        self.assertTrue(out.startswith("sphStudy: runs a case over a sweep of settings"))
        self.assertIn("Usage: sphStudy <case-dir> <study-dict> [options]", out)


class ShippedStudies(Scratch):
    def test_everyTutorialStudyDictionaryNamesEntriesOfItsCase(self):
        """Each tutorial's study dictionaries (system/*studyDict, *StudyDict)
        pass -list against their tutorial: every setting names an entry the
        case has, so a GPU call is never spent on a study that stops at a typo."""
        tutorials = os.path.join(SOURCE, "tutorials")
        found = 0
        for case in sorted(os.listdir(tutorials)):
            system = os.path.join(tutorials, case, "system")
            for name in sorted(os.listdir(system)) if os.path.isdir(system) else []:
                if not name.lower().endswith("studydict"):
                    continue
                found += 1
                with self.subTest(study=case + "/" + name):
                    rc, out, err = run_study(os.path.join(tutorials, case), os.path.join(system, name),
                                             "-list", "-output", os.path.join(self.dir, case + name))
                    self.assertEqual(rc, 0, err)
                    self.assertGreater(len(out.splitlines()), 0)
        self.assertGreaterEqual(found, 12)


if __name__ == "__main__":
    unittest.main()
