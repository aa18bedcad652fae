#!/usr/bin/env python3
"""Tests of bin/gpuCheck --keep and bin/gpuBatch, run on the CPU backend
(-device cpu) with the tiny dam break of tests/study/cases and the
executables of $SPH_BUILD_DIR/bin (set by tests/deviceScripts/CMakeLists.txt).
The GPU stages (nvidia-smi) fail on a machine without one; the tests look at
the solve stage and the kept case only.

    python3 deviceScriptsTest.py [-v] [KeepGoesOn|BatchPacking]
"""
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
GPUCHECK = os.path.join(SOURCE, "bin", "gpuCheck")
GPUBATCH = os.path.join(SOURCE, "bin", "gpuBatch")
CASE = os.path.join(SOURCE, "tests", "study", "cases", "damBreakTiny")
BUILD = os.environ.get("SPH_BUILD_DIR", os.path.join(SOURCE, "build"))
LABEL = os.path.basename(CASE)


def written_times(case):
    """The case's written times (numeric folders with a state), sorted."""
    times = []
    for name in os.listdir(case):
        if os.path.isfile(os.path.join(case, name, "particles.h5")):
            try:
                times.append(float(name))
            except ValueError:
                pass
    return sorted(times)


def solver_log(case):
    """The case's log.sphFsiFoam ("" before the solver has started)."""
    try:
        with open(os.path.join(case, "log.sphFsiFoam")) as f:
            return f.read()
    except FileNotFoundError:
        return ""


class KeepGoesOn(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="deviceScripts-")
        self.keep = os.path.join(self.tmp, "keep")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def solve(self, out, *settings):
        args = [GPUCHECK, "--no-build", "--build-dir", BUILD, "--no-tests", "--no-bench",
                "--device", "cpu", "--keep", self.keep, "--solve", CASE]
        for s in settings:
            args += ["--set", s]
        p = subprocess.run(args, capture_output=True, text=True, env=dict(os.environ, OUT=out))
        with open(os.path.join(out, "summary.txt")) as f:
            summary = f.read()
        self.assertRegex(summary, r"solve " + LABEL + r" +ok", p.stdout + p.stderr)
        return summary

    def test_aSecondCallGoesOnFromTheLatestState(self):
        case = os.path.join(self.keep, LABEL)
        self.solve(os.path.join(self.tmp, "out1"), "system/controlDict:endTime=0.002")
        self.assertEqual(written_times(case), [0.0, 0.002])
        self.solve(os.path.join(self.tmp, "out2"), "system/controlDict:endTime=0.004")
        self.assertEqual(written_times(case), [0.0, 0.002, 0.004])
        log = solver_log(case)
        self.assertIn("Starting time loop at t = 0.002 (step 10)", log)
        # the second call's output holds the second run's log
        with open(os.path.join(self.tmp, "out2", "solve", LABEL, "log.sphFsiFoam")) as f:
            self.assertEqual(f.read(), log)

    def test_aRunCutOffWritesItsStateAndTheNextCallGoesOn(self):
        # as gpuBatch stops a gpuCheck at its time limit: timeout's SIGTERM to
        # the whole group; far more steps than the 8 s, no state on the way
        case = os.path.join(self.keep, LABEL)
        out = os.path.join(self.tmp, "out1")
        p = subprocess.run(["timeout", "8", GPUCHECK, "--no-build", "--build-dir", BUILD, "--no-tests",
                            "--no-bench", "--device", "cpu", "--keep", self.keep, "--solve", CASE,
                            "--set", "system/controlDict:endTime=1000",
                            "--set", "system/controlDict:writeInterval=1000"],
                           capture_output=True, text=True, env=dict(os.environ, OUT=out))
        self.assertEqual(p.returncode, 124, p.stdout + p.stderr)
        # timeout returns when gpuCheck has gone; the solver, which got the
        # signal too, may still be writing its state
        for _ in range(120):
            if "\nEnd\n" in solver_log(case):
                break
            time.sleep(0.5)
        self.assertIn("SIGTERM received", solver_log(case))
        times = written_times(case)
        self.assertEqual(len(times), 2, times)
        stopped = times[-1]
        self.assertGreater(stopped, 0)
        end = stopped + 0.002
        self.solve(os.path.join(self.tmp, "out2"), "system/controlDict:endTime=%.6g" % end)
        log = solver_log(case)
        self.assertRegex(log, r"Starting time loop at t = %s " % re.escape("%g" % stopped))
        self.assertNotIn("SIGTERM", log)
        self.assertAlmostEqual(written_times(case)[-1], end, places=6)

    def test_withoutKeepNothingIsLeft(self):
        out = os.path.join(self.tmp, "out")
        p = subprocess.run([GPUCHECK, "--no-build", "--build-dir", BUILD, "--no-tests", "--no-bench",
                            "--device", "cpu", "--solve", CASE], capture_output=True, text=True,
                           env=dict(os.environ, OUT=out, TMPDIR=self.tmp))
        self.assertRegex(p.stdout, r"solve " + LABEL + r" +ok")
        self.assertEqual(sorted(os.listdir(self.tmp)), ["out"])


class BatchPacking(unittest.TestCase):
    """gpuBatch inside this repository: --keep .device-work, as on the GPU machine."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="deviceScripts-")
        self.work = os.path.join(SOURCE, ".device-work")
        self.case = os.path.join(self.work, LABEL)
        shutil.rmtree(self.case, ignore_errors=True)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)
        shutil.rmtree(self.case, ignore_errors=True)
        if os.path.isdir(self.work) and not os.listdir(self.work):
            os.rmdir(self.work)

    def study(self, runs):
        """(a study dictionary with these runs, an empty output folder)"""
        study = os.path.join(self.tmp, "studyDict")
        with open(study, "w") as f:
            f.write('FoamFile { format ascii; class dictionary; object studyDict; }\n' + runs + '\n')
        out = os.path.join(self.tmp, "out")
        os.makedirs(out)
        return study, out

    def test_theOutputComesBackInOneArchive(self):
        out = os.path.join(self.tmp, "out")
        os.makedirs(out)
        p = subprocess.run([GPUBATCH, "--build-dir", BUILD, "100",
                            "--no-tests --no-bench --device cpu --keep .device-work --solve " + CASE],
                           capture_output=True, text=True, env=dict(os.environ, OUT=out))
        self.assertIn("=== [1] exit code", p.stdout)
        self.assertEqual(written_times(self.case), [0.0, 0.002, 0.004])
        # nothing over 1 MiB: no large.tgz parts; progress.tgz stays only
        # when a stage failed (here nvidia-smi, without a GPU)
        listing = sorted(os.listdir(out))
        self.assertIn("results.tgz", listing)
        self.assertFalse([n for n in listing if n.startswith("large")], listing)
        with tarfile.open(os.path.join(out, "results.tgz")) as t:
            names = t.getnames()
        self.assertIn("work/1/summary.txt", names)
        self.assertIn("work/1/solve/" + LABEL + "/log.sphFsiFoam", names)

    def test_aStudyComesBackWithItsTablesAndLogsButNoStates(self):
        study, out = self.study('runs { short { "system/controlDict/endTime" 0.002; } }')
        scratch_before = {n for n in os.listdir("/tmp") if n.startswith("gpuBatchStudy.")}
        p = subprocess.run([GPUBATCH, "--build-dir", BUILD, "100", "study %s %s -device cpu" % (CASE, study)],
                           capture_output=True, text=True, env=dict(os.environ, OUT=out))
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertIn("=== [1] sphStudy " + CASE, p.stdout)
        self.assertIn("=== [1] exit code 0", p.stdout)
        with tarfile.open(os.path.join(out, "results.tgz")) as t:
            names = t.getnames()
            rows = t.extractfile("work/1/study.csv").read().decode()
        self.assertIn("work/1/study.md", names)
        self.assertIn("work/1/short/log.sphFsiFoam", names)
        self.assertIn("work/1/short/postProcessing/front/front.metric", names)
        self.assertFalse([n for n in names if n.endswith(".h5")], names)
        self.assertRegex(rows, r"\nshort,ok,,[^,]*,cpu,")
        # the scratch folder is gone
        self.assertEqual({n for n in os.listdir("/tmp") if n.startswith("gpuBatchStudy.")}, scratch_before)

    def test_aStudyStoppedAtTheLimitStillBringsTheTableOfTheRunsItFinished(self):
        study, out = self.study('runs { short { "system/controlDict/endTime" 0.002; } '
                                'long { "system/controlDict/endTime" 100; } }')
        # 45 s: 30 s for the study, 10 of them kept back for the table
        p = subprocess.run([GPUBATCH, "--build-dir", BUILD, "45", "study %s %s -device cpu" % (CASE, study)],
                           capture_output=True, text=True, env=dict(os.environ, OUT=out), timeout=120)
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        self.assertIn("sphStudy stopped at the time limit", p.stdout)
        with tarfile.open(os.path.join(out, "results.tgz")) as t:
            table = t.extractfile("work/1/study.md").read().decode()
        self.assertIn("| short | ok |", table)
        self.assertNotIn("| long |", table)

    def test_aStudyWithoutItsDictionaryIsRefusedAndTheNextArgumentStillRuns(self):
        out = os.path.join(self.tmp, "out")
        os.makedirs(out)
        p = subprocess.run([GPUBATCH, "--build-dir", BUILD, "100", "study " + CASE,
                            "--no-tests --no-bench --device cpu --keep .device-work --solve " + CASE],
                           capture_output=True, text=True, env=dict(os.environ, OUT=out), timeout=200)
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        self.assertIn("=== [1] not started: 'study %s' needs a case and a study dictionary" % CASE, p.stdout)
        self.assertIn("=== [2] exit code", p.stdout)
        self.assertTrue(os.path.isfile(os.path.join(out, "results.tgz")))


if __name__ == "__main__":
    unittest.main()
