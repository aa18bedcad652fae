#!/usr/bin/env python3
"""The CPU-feasible extremes of docs/stability.md that tests elsewhere do not
cover, run with the executables of $SPH_BUILD_DIR/bin on copies of the
coarse cases in cases/, judged by the figures of stabilityRun:

    python3 stabilityTest.py [-v] [TankTimeStep|ThinWall|AllSpringsBroken|SolidAboveItsStep|WaterWithoutDissipation|EmptyScene|Plate]

(Covered elsewhere, docs/stability.md cites them: a single particle and walls
without fluid (TinyScene.*), particles leaving the domain (LeavingDomain.*),
a too small c0 and a non-finite initial state (Unstable.*) in
tests/applications/stabilityTest.cpp; the refusal of a fixed deltaT above a
limit in tests/regression/timeStepRefusalTest.cpp.)
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
BUILD = os.environ.get("SPH_BUILD_DIR", os.path.join(SOURCE, "build"))
RUN = os.path.join(HERE, "stabilityRun")
ENV = dict(os.environ, PATH=os.pathsep.join([os.path.join(BUILD, "bin"), os.environ.get("PATH", "")]),
           OMP_NUM_THREADS=os.environ.get("OMP_NUM_THREADS", "1"))
SQRT_G_H = (9.81 * 0.1) ** 0.5  # the tank's sqrt(g H), H = 0.1 m
DP_TANK = 0.02


def read(path):
    with open(path, errors="replace") as f:
        return f.read()


class CaseRun(unittest.TestCase):
    """A copy of cases/<name> in a temporary folder, edited and run."""

    def copy(self, name):
        self.tmp = tempfile.mkdtemp(prefix="sphStability-")
        self.addCleanup(shutil.rmtree, self.tmp, True)
        self.case = os.path.join(self.tmp, name)
        shutil.copytree(os.path.join(HERE, "cases", name), self.case)

    def set(self, path, entry, value):
        p = subprocess.run([os.path.join(BUILD, "bin", "sphDictionary"), os.path.join(self.case, path),
                            "-entry", entry, "-set", value], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)

    def run_case(self):
        """(exit code, solver log, {figure: value}) of stabilityRun -device cpu."""
        rc = subprocess.run([sys.executable, RUN, "-device", "cpu"], cwd=self.case, env=ENV).returncode
        log_path = os.path.join(self.case, "log.sphFsiFoam")
        log = read(log_path) if os.path.isfile(log_path) else ""
        words = read(os.path.join(self.case, "postProcessing", "stability", "stability.metric")).split()
        return rc, log, {k: float(v) for k, v in zip(words[0::2], words[1::2])}

    def audit_stop(self, log, phase):
        """(kinetic energy, energy given, step, time, last good state) of the
        energy audit's stop of phase 'solid' or 'fluid' in the solver's log"""
        m = re.search(r"FATAL ERROR: Unstable solution\s*\n\s*particle id [0-9]+ \(%s, body 0\) has the largest "
                      r"speed of the %s, .* while the %s's kinetic energy (\S+) J is above 2 times the energy it "
                      r"was given, (\S+) J .*\[field %s energy\] at position \([^)]*\) after step ([0-9]+) "
                      r"\(t = ([0-9.e-]+)\)\. This state was not written; the last good state is time (\S+) \(step"
                      % ((phase,) * 4), log)
        self.assertIsNotNone(m, log)
        return float(m.group(1)), float(m.group(2)), int(m.group(3)), float(m.group(4)), m.group(5)

    def times(self):
        """The case's written time folder names, by time."""
        names = [d for d in os.listdir(self.case) if os.path.isfile(os.path.join(self.case, d, "particles.h5"))]
        return sorted(names, key=float)


class TankTimeStep(CaseRun):
    # the coarse tank: predicted acoustic limit 0.25 h / c0 = 5e-4 s
    def test_halfThePredictedLimitStaysAtRest(self):
        self.copy("tank")
        self.set("system/controlDict", "deltaT", "2.5e-4")
        self.set("system/controlDict", "endTime", "0.15")
        rc, log, f = self.run_case()
        self.assertEqual(rc, 0, log)
        self.assertEqual(f["acousticLimit"], 5e-4)
        self.assertEqual(f["deltaTOverLimit"], 0.5)
        self.assertNotIn("allowDeltaTAboveLimit yes: running anyway", log)
        # at rest: rms speed below 1 % of sqrt(g H), surface within dp/4, nothing lost
        self.assertLess(f["water_maxVrms"], 0.01 * SQRT_G_H)
        self.assertLess(f["surface_maxDrift"], DP_TANK / 4)
        self.assertEqual(f["surface_dry"], 0)
        self.assertEqual(f["removed"], 0)
        self.assertEqual(f["water_nonFinite"], 0)
        self.assertEqual(f["water_samples"], 61)  # every 10 of 600 steps, and the first
        # the fluid's energy audit: the start transient stays below its floor
        audit = re.search(r"^Energy audits, .*: fluid at most (\S+) \(t = ", log, re.M)
        self.assertIsNotNone(audit, log)
        self.assertLess(float(audit.group(1)), 0.2)

    def test_fiveTimesThePredictedLimitStopsWithTheDiagnosticAndKeepsTheLastGoodState(self):
        # docs/stability.md: 4.5x runs 3 s, 5x stops within 0.3 s
        self.copy("tank")
        self.set("system/controlDict", "deltaT", "2.5e-3")
        self.set("system/controlDict", "endTime", "1")
        self.set("system/controlDict", "writeInterval", "0.05")
        rc, log, f = self.run_case()
        self.assertEqual(rc, 1, log)
        self.assertIn("(allowDeltaTAboveLimit yes: running anyway, 5 times the limit)", log)
        m = re.search(r"FATAL ERROR: Unstable solution\s*\n\s*particle id ([0-9]+) \(fluid, body 0\) has .*\[field "
                      r"(position|velocity|speed|density|pressure|fluid energy)\] at position \([^)]*\) after step ([0-9]+) "
                      r"\(t = ([0-9.e-]+)\)\. This state was not written; the last good state is time (\S+) "
                      r"\(step ([0-9]+),", log)
        self.assertIsNotNone(m, log)
        step, good_name, good_step = int(m.group(3)), m.group(5), int(m.group(6))
        self.assertEqual(f["failedStep"], step)
        self.assertLessEqual(step, 400, "it should break well before 1 s")
        # the last good state is the last time written, 20 steps apart, before the failed step
        self.assertEqual(self.times()[-1], good_name)
        self.assertEqual(good_step, (step - 1) // 20 * 20)
        self.assertAlmostEqual(float(good_name), good_step * 2.5e-3, places=9)
        self.assertNotIn("\nEnd\n", log)


class ThinWall(CaseRun):
    def test_aOneLayerWallLetsTheWaterThroughAndTheLeakIsCounted(self):
        # kernel support 2h = 3 dp, one wall layer: the warning at blockParticles,
        # then the water leaks through the floor and leaves the domain (5 dp
        # below), removed and counted; the run goes on
        self.copy("tank")
        self.set("system/blockParticlesDict", "walls/tank",
                 "{ type box; min (0 0 0); max (0.2 0.08 0.14); openTop yes; layers 1; }")
        self.set("system/controlDict", "endTime", "1.4")
        self.set("system/controlDict", "deltaT", "4e-4")
        rc, log, f = self.run_case()
        self.assertEqual(rc, 0, log)
        self.assertIn("1 layers do not fill the kernel support 2h = 3 dp",
                      read(os.path.join(self.case, "log.blockParticles")))
        self.assertGreater(f["removed"], 150)  # of 200 fluid particles (185 by 1.39 s in tankThinWall)
        self.assertGreater(f["surface_maxDrift"], DP_TANK)
        self.assertEqual(f["water_nonFinite"], 0)
        self.assertIn("fluid", re.findall(r"removed [0-9]+ particles that left the domain \(total [0-9]+; (\w+)", log))


class AllSpringsBroken(CaseRun):
    def test_aPlateWhoseSpringsBreakAtOnceRunsWithFiniteFields(self):
        # failure strain 1e-9: the springs break under the first strains; the
        # plate falls apart into free particles (damage 1) and the run ends with
        # finite energies (the stress enters the strain energy). Since particles
        # left with fewer than 7 springs detach (fracture/breakSprings.H), 76 %
        # of the particles are damaged at 40 us and 1220 of the 1950 have no
        # spring left (debris; one piece remains): before that rule 85 % were
        # damaged and more than 10 pieces held the others
        self.copy("crackPlate")
        self.set("constant/physicalProperties", "materials/glass/failureStrain", "1e-9")
        self.set("system/controlDict", "endTime", "4e-5")
        rc, log, f = self.run_case()
        self.assertEqual(rc, 0, log)
        self.assertEqual(f["crackSample_maxDamage"], 1)
        self.assertGreater(f["crackSample_meanDamage"], 0.5)
        self.assertGreater(f["crackSample_damagedFraction"], 0.7)
        self.assertGreater(f["crackSample_debris"], 0.5 * 1950)
        self.assertEqual(f["plate_nonFinite"], 0)
        self.assertEqual(f["removed"], 0)


class SolidAboveItsStep(CaseRun):
    # the coarse crack plate: predicted acoustic limit 0.25 h / c_L = 1.969e-7 s
    def run_at(self, delta_t):
        """run_case of the crack plate at the fixed step delta_t"""
        self.copy("crackPlate")
        self.set("system/controlDict", "adjustTimeStep", "no")
        self.set("system/controlDict", "allowDeltaTAboveLimit", "yes")
        self.set("system/controlDict", "deltaT", delta_t)
        return self.run_case()

    def test_aFracturingPlateAboveItsStableStepStopsOnTheEnergyAudit(self):
        # docs/stability.md: at 2.25x the limit the plate used to shatter into
        # 115-224 fragments in a run that ended "ok"; the energy audit stops it
        # when the plate's kinetic energy passes twice the energy it was given
        # (at step 50 of 226 on the CPU), before the fragments fly
        rc, log, f = self.run_at("4.4303e-7")
        self.assertEqual(rc, 1, log)
        kinetic, supplied, step, _, good_name = self.audit_stop(log, "solid")
        self.assertGreater(kinetic, 2 * supplied)
        self.assertLess(step, 100)
        self.assertEqual(self.times()[-1], good_name)
        self.assertNotIn("\nEnd\n", log)

    def test_twiceThePredictedLimitRunsToTheEnd(self):
        # 2x: the same crack as at the limit (docs/stability.md), no stop
        rc, log, f = self.run_at("3.938e-7")
        self.assertEqual(rc, 0, log)
        self.assertIn("\nEnd\n", log)
        # the step line's |v|max after step 1: a surface particle of the loaded
        # faces starts at rest and gets a = 2 t dp^2 / (rho dp^3) from the
        # traction t = 1 MPa (rho 2450, dp 2 mm), v = a deltaT = 0.1607 m/s
        first = re.search(r"^Time = \S+ +step = 1 +deltaT = \S+ +\|v\|max = (\S+) ", log, re.M)
        self.assertIsNotNone(first, log)
        self.assertAlmostEqual(float(first.group(1)), 2 * 1e6 * 3.938e-7 / (2450 * 0.002), delta=0.002)
        # the crack of the run at the limit (damaged fraction 0.069 there), not a shattered plate
        self.assertGreater(f["crackSample_damagedFraction"], 0.03)
        self.assertLess(f["crackSample_damagedFraction"], 0.1)
        self.assertLessEqual(f["crackSample_fragments"], 2)


class WaterWithoutDissipation(CaseRun):
    def test_theSlowGrowthAtRestStopsOnTheFluidEnergyAudit(self):
        # docs/stability.md: the tank without density diffusion and artificial
        # viscosity grows a spurious motion past 1 % of sqrt(g H) at 1.95 s
        # that no other health rule catches. The fluid's energy audit stops it
        # once the water's kinetic energy passes 1/2 M (1e-3 c0)^2 (its floor:
        # the water at rest has released no energy to move with), at 2.51 s on
        # the CPU; the default scheme stays below a tenth of the bound
        # (TankTimeStep, docs/stability.md)
        self.copy("tank")
        self.set("system/sphSchemes", "densityDiffusion/delta", "0")
        self.set("system/sphSchemes", "artificialViscosity/beta1", "0")
        self.set("system/controlDict", "endTime", "3.5")
        rc, log, f = self.run_case()
        self.assertEqual(rc, 1, log)
        kinetic, given, _, t, good_name = self.audit_stop(log, "fluid")
        # the floor of the tank's 1.6 kg of water at c0 = 15 m/s: 1.8e-4 J
        floor = 0.5 * 200 * 1000 * DP_TANK ** 3 * (1e-3 * 15) ** 2
        self.assertGreater(kinetic, 2 * max(given, 0) + floor)
        self.assertLess(kinetic, 2 * max(given, 0) + 1.1 * floor, "stopped in the step it passed the bound")
        self.assertGreater(t, 1.5)
        self.assertLess(t, 3.5)
        self.assertEqual(self.times()[-1], good_name)
        self.assertNotIn("\nEnd\n", log)


class EmptyScene(CaseRun):
    def test_aCaseWithoutParticlesRunsAndWritesEmptyStates(self):
        self.copy("tank")
        with open(os.path.join(self.case, "system", "blockParticlesDict"), "w") as d:
            d.write("FoamFile { format ascii; class dictionary; object blockParticlesDict; }\n"
                    "dp 0.02;\ndomain { min (0 0 0); max (0.2 0.1 0.2); }\n")
        text = read(os.path.join(self.case, "system", "controlDict"))
        with open(os.path.join(self.case, "system", "controlDict"), "w") as c:
            c.write(text[:text.index("functions")])  # no body to sample
        self.set("system/controlDict", "endTime", "0.01")
        rc, log, f = self.run_case()
        self.assertEqual(rc, 0, log)
        self.assertIn("Reading time 0: 0 particles", log)
        self.assertIn("    writing time 0.01 (0 particles)", log)
        self.assertIn("\nEnd\n", log)
        self.assertEqual(self.times(), ["0", "0.01"])


class Plate(CaseRun):
    def test_nearlyIncompressibleSolidKeepsItsEnergy(self):
        # nu = 0.499: K = 167 E, c_L = 578 m/s; 1000 adjustable steps
        self.copy("plate")
        self.set("constant/physicalProperties", "materials/rubber/nu", "0.499")
        self.set("system/controlDict", "endTime", "0.00281")
        self.set("system/controlDict", "writeInterval", "0.00281")
        rc, log, f = self.run_case()
        self.assertEqual(rc, 0, log)
        self.assertLessEqual(f["plate_energyRatio"], 1.01)
        self.assertGreater(f["plate_lastEnergyRatio"], 0.5)
        self.assertEqual(f["plate_nonFinite"], 0)


if __name__ == "__main__":
    unittest.main()
