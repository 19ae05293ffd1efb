#!/usr/bin/env python3
"""Campaigns on a private one-node Slurm cluster (slurm_cluster.py), as the README promises:
  - `srun --mpi=pmix -n 2` montecarlo and window write the bytes of a plain single-process run;
  - `sbatch scripts/slurm_campaign.sh`, stopped by the SIGTERM its `--signal` asks for, ends
    with exit 143 after committed chunks, and the same sbatch line again resumes the campaign
    to the bytes of a plain run;
  - a rank that fails under srun ends the step with a non-zero exit and a message naming it.
The cluster is always stopped, no daemon or job process left behind, a failing case included
(and, by a watchdog, when this script is killed outright). Every command and wait is bounded
by a timeout. Exit 77 (ctest's SKIP_RETURN_CODE) when Slurm or munge is not installed.

  tests/slurm_cluster_test.py --binary build/unthrottled [--keep]   (from any folder)
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

from slurm_cluster import PROGRAMS, SOURCE, Cluster, find_program, start_watchdog, stop_on_sigterm, tail

SKIP = 77
DISPERSED = os.path.join(SOURCE, "scenarios", "paper_landing_dispersed.yaml")
# The campaign every Monte Carlo case runs: 2000 runs take 1.8 s of one core here; the default
# chunk is runs / 100 = 20 runs, so a stop after two chunks leaves most of it to the resume.
RUNS, SEED, CHUNK = 2000, 9, 20


def read(path):
    with open(path, "rb") as f:
        return f.read()


CLUSTER = None
BINARY = None


def chunk_files(out):
    try:
        return sum(1 for f in os.listdir(os.path.join(out, "chunks"))
                   if f.startswith("chunk_") and ".tmp." not in f)
    except OSError:
        return 0


class SlurmCluster(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = CLUSTER.path("work")
        os.makedirs(cls.work, exist_ok=True)
        plain = os.path.join(cls.work, "plain")
        r = subprocess.run([BINARY, "montecarlo", DISPERSED, "--runs", str(RUNS), "--seed", str(SEED),
                            "--threads", "1", "--out", plain], cwd=SOURCE, timeout=120,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        assert r.returncode == 0, r.stdout
        cls.plain = {f: read(os.path.join(plain, f)) for f in ("runs.csv", "summary.json")}
        assert cls.plain["runs.csv"].count(b"\n") == RUNS + 1  # header and one line per run

    def setUp(self):
        self.started = time.monotonic()

    def tearDown(self):
        print(f"[{time.monotonic() - self.started:.1f} s] ", end="", flush=True)

    def srun(self, args, timeout=120):
        return CLUSTER.run(["timeout", "-k", "5", str(timeout), "srun", "--mpi=pmix"] + args,
                           timeout=timeout + 15)

    def assertSameFiles(self, out, expected, context):
        for name, content in expected.items():
            self.assertTrue(os.path.exists(os.path.join(out, name)), f"{out}/{name} missing:\n{context}")
            self.assertEqual(read(os.path.join(out, name)), content, f"{name} differs:\n{context}")

    def job(self, job_id):
        """The job's fields as `scontrol show job` prints them (on one line: -o)."""
        line = CLUSTER.run(["scontrol", "-o", "show", "job", job_id], timeout=20).stdout
        return dict(re.findall(r"(\w+)=(\S*)", line))

    def wait_job(self, job_id, seconds):
        deadline = time.monotonic() + seconds
        while True:
            fields = self.job(job_id)
            if fields.get("JobState") not in ("PENDING", "CONFIGURING", "RUNNING", "COMPLETING", None):
                return fields
            if time.monotonic() > deadline:
                self.fail(f"job {job_id} still {fields.get('JobState')} after {seconds} s\n" + CLUSTER.logs())
            time.sleep(0.2)

    def test_pmix_is_offered(self):
        r = CLUSTER.run(["srun", "--mpi=list"], timeout=30)
        self.assertIn("pmix", r.stdout)

    def test_srun_montecarlo_two_ranks_writes_the_bytes_of_a_plain_run(self):
        out = os.path.join(self.work, "srun_montecarlo")
        r = self.srun(["-n", "2", BINARY, "montecarlo", DISPERSED, "--runs", str(RUNS), "--seed", str(SEED),
                       "--threads", "1", "--progress", "--out", out])
        self.assertEqual(r.returncode, 0, r.stdout)
        self.assertIn(f"montecarlo: {RUNS} items in", r.stdout)
        self.assertIn(" on 2 rank(s) x 1 thread(s)", r.stdout, "one MPI job, not two plain runs")
        self.assertEqual(r.stdout.count("success rate"), 1, "rank 0 alone reports:\n" + r.stdout)
        self.assertSameFiles(out, self.plain, r.stdout)

    def test_srun_window_two_ranks_writes_the_bytes_of_a_plain_run(self):
        # The solid-motor scenario on a 7 x 7 grid (of 41 x 41), its motor file named absolutely.
        with open(os.path.join(SOURCE, "scenarios", "solid_landing.yaml")) as f:
            yaml = f.read()
        for old, new in (("file: ../data/motors/", "file: " + os.path.join(SOURCE, "data", "motors") + "/"),
                         ("ignition_points: 41", "ignition_points: 7"), ("thrust_points: 41", "thrust_points: 7")):
            self.assertIn(old, yaml)
            yaml = yaml.replace(old, new)
        scenario = os.path.join(self.work, "window.yaml")
        with open(scenario, "w") as f:
            f.write(yaml)
        plain, out = os.path.join(self.work, "window_plain"), os.path.join(self.work, "window_srun")
        r = subprocess.run([BINARY, "window", scenario, "--threads", "1", "--out", plain], cwd=SOURCE,
                           timeout=120, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.assertEqual(r.returncode, 0, r.stdout)
        expected = {f: read(os.path.join(plain, f)) for f in ("window.csv", "window.json")}
        self.assertIn(b"\nplain,", expected["window.csv"])
        r = self.srun(["-n", "2", BINARY, "window", scenario, "--threads", "1", "--chunk", "5", "--progress",
                       "--out", out])
        self.assertEqual(r.returncode, 0, r.stdout)
        self.assertIn(" on 2 rank(s) x 1 thread(s)", r.stdout, "one MPI job, not two plain runs")
        self.assertSameFiles(out, expected, r.stdout)

    def test_failing_rank_ends_the_step_with_its_message(self):
        out = os.path.join(self.work, "failing")
        missing = os.path.join(out, "missing.yaml")
        programs = os.path.join(self.work, "failing.conf")
        with open(programs, "w") as f:  # srun --multi-prog: rank 1 is given a missing scenario
            f.write(f"0 {BINARY} montecarlo {DISPERSED} --runs 400 --threads 1 --out {out}\n"
                    f"1 {BINARY} montecarlo {missing} --runs 400 --threads 1 --out {out}\n")
        r = self.srun(["-n", "2", "--multi-prog", programs], timeout=60)
        self.assertNotEqual(r.returncode, 0, r.stdout)
        self.assertNotEqual(r.returncode, 124, "timed out:\n" + r.stdout)
        self.assertIn(f"unthrottled: rank 1 of 2: {missing}", r.stdout)
        self.assertFalse(os.path.exists(os.path.join(out, "runs.csv")))

    def sbatch(self, jobdir, out):
        """The batch script as a user submits it (its time limit and --signal), on one node:
        2 ranks x 1 thread."""
        r = CLUSTER.run(["sbatch", "--parsable", "--chdir=" + jobdir, "--nodes=1", "--ntasks-per-node=2",
                         "--cpus-per-task=1", "--output=" + jobdir + "/job-%j.log",
                         os.path.join(SOURCE, "scripts", "slurm_campaign.sh"), DISPERSED, str(RUNS), str(SEED)],
                        timeout=30, env={"OUT": out})  # sbatch --export=ALL,OUT=... would cost a login shell
        self.assertEqual(r.returncode, 0, r.stdout)
        return r.stdout.strip().split(";")[0]

    def test_sbatch_stopped_by_sigterm_then_resubmitted_writes_the_bytes_of_a_plain_run(self):
        # The batch script runs `build/unthrottled` from its folder: the binary under test.
        jobdir = os.path.join(self.work, "sbatch")
        os.makedirs(jobdir)
        os.symlink(os.path.dirname(BINARY), os.path.join(jobdir, "build"))
        out = os.path.join(jobdir, "out")
        job_id = self.sbatch(jobdir, out)
        deadline = time.monotonic() + 60
        while chunk_files(out) < 2 and time.monotonic() < deadline and self.job(job_id).get("JobState") in (
                "PENDING", "CONFIGURING", "RUNNING"):
            time.sleep(0.05)
        # What the script's --signal=TERM@120 does before the time limit, at once: SIGTERM to
        # every task of the job's steps, not to the batch shell (sbatch(1), scancel(1)).
        # slurmctld checks time limits every 30 s, so a one-minute limit would stop the job
        # anywhere in its first 30 s (seen here: --time=1 --signal=TERM@30 signalled at the
        # controller's first check, 8 s into the job).
        self.assertEqual(CLUSTER.run(["scancel", "--signal=TERM", job_id], timeout=20).returncode, 0)
        stopped = self.wait_job(job_id, 60)
        log = tail(os.path.join(jobdir, f"job-{job_id}.log"), 40)
        self.assertEqual(stopped["JobState"], "FAILED", log)
        self.assertEqual(stopped["ExitCode"], "143:0", "128 + SIGTERM from srun's tasks:\n" + log)
        committed = chunk_files(out)
        self.assertGreaterEqual(committed, 2, log)
        self.assertLess(committed, RUNS // CHUNK, "stopped part-way:\n" + log)
        self.assertIn(f"montecarlo: stopped by SIGTERM after committing {committed * CHUNK} of {RUNS} items; "
                      f"continue with --resume {out}", log)
        self.assertFalse(os.path.exists(os.path.join(out, "runs.csv")))
        # The same sbatch line again: the script's --resume continues from the committed chunks.
        job_id = self.sbatch(jobdir, out)
        finished = self.wait_job(job_id, 120)
        log = tail(os.path.join(jobdir, f"job-{job_id}.log"), 40)
        self.assertEqual((finished["JobState"], finished["ExitCode"]), ("COMPLETED", "0:0"), log)
        self.assertIn(" on 2 rank(s) x 1 thread(s)", log)
        self.assertSameFiles(out, self.plain, log)
        self.assertFalse(os.path.exists(os.path.join(out, "chunks")), log)


def main():
    global CLUSTER, BINARY
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", required=True, help="the unthrottled program under test")
    parser.add_argument("--keep", action="store_true", help="keep the cluster's folder (logs)")
    args = parser.parse_args()
    BINARY = os.path.abspath(args.binary)
    missing = [p for p in PROGRAMS if not find_program(p)]
    if missing:
        print(f"SKIP: Slurm or munge not installed (no {', '.join(missing)}); "
              "scripts/deps.sh installs slurm-wlm and munge")
        return SKIP
    root = tempfile.mkdtemp(prefix="unthrottled_slurm_")
    CLUSTER = Cluster(root)
    start_watchdog(CLUSTER.conf)
    signal.signal(signal.SIGTERM, stop_on_sigterm)
    ok = False
    started = time.monotonic()
    interrupted = False
    try:
        CLUSTER.start()
        print(f"cluster up in {time.monotonic() - started:.1f} s ({root}, node {CLUSTER.node_name})", flush=True)
        suite = unittest.defaultTestLoader.loadTestsFromTestCase(SlurmCluster)
        ok = unittest.TextTestRunner(verbosity=2, stream=sys.stdout).run(suite).wasSuccessful()
    except KeyboardInterrupt:
        interrupted = True
        print("interrupted")
    finally:
        if not ok:
            print(CLUSTER.logs())
        left = CLUSTER.stop()
        if left:
            print(f"killed {len(left)} processes the daemons left behind: {left}")
        print(f"cluster stopped; {time.monotonic() - started:.1f} s in all", flush=True)
        if args.keep or not ok:
            print("cluster folder kept:", root)
        else:
            shutil.rmtree(root, ignore_errors=True)
    return 128 + signal.SIGTERM if interrupted else 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
