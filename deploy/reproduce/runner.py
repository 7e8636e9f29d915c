"""Trains one run with deploy/run_local.sh, resumably, then scores it.

A run's folder (runs/reproduce/<id>/) holds the cluster's run directory and
`trained_s`, the training seconds done so far, updated every few seconds:
an interrupted run resumes from its last checkpoint for the rest of its
budget. A finished run leaves results/runs/<id>.json (committed with the
code, so later sessions never train it again).
"""
import json
import os
import signal
import subprocess
import sys
import time

from configs import write_configs
import curves

TICK_S = 5


def read_int(path, default=0):
    try:
        with open(path) as f:
            return int(f.read().strip() or default)
    except FileNotFoundError:
        return default


def write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


class Runner:
    def __init__(self, root, work, results, budget_s, actors, episodes, progress, domain=0):
        self.root, self.work, self.results, self.domain = root, work, results, domain
        self.budget_s, self.actors, self.episodes = budget_s, actors, episodes
        self.progress = progress  # progress(run, phase, done_s, total_s)
        self.build = os.environ.get("FLATSLIDE_BUILD_DIR", os.path.join(root, "build"))

    def result_path(self, run):
        return os.path.join(self.results, "runs", run.id + ".json")

    def done(self, run):
        return os.path.exists(self.result_path(run))

    def run_dir(self, run):
        return os.path.join(self.work, run.id)

    def train(self, run):
        run_dir = self.run_dir(run)
        paths = write_configs(self.root, run, run_dir, os.path.join(self.work, "demos"))
        trained_file = os.path.join(run_dir, "trained_s")
        trained = read_int(trained_file)
        left = self.budget_s - trained
        if left <= 0:
            return
        resume = os.path.isdir(os.path.join(run_dir, "checkpoint"))
        cmd = [os.path.join(self.root, "deploy", "run_local.sh"), "--actors", str(self.actors),
               "--run-dir", run_dir, "--duration", str(left), "--no-build",
               "--domain", str(self.domain),
               "--config", paths["default.yaml"], "--train-config", paths["train.yaml"],
               "--cluster-config", paths["cluster.yaml"]]
        cmd += ["--resume"] if resume else (["--demos-first"] if run.alg1 else [])
        self.supervise(run, cmd, trained, trained_file)

    def supervise(self, run, cmd, trained, trained_file):
        """Runs cmd, counting its training time (after B_d is recorded)."""
        log = open(os.path.join(self.run_dir(run), "run_local.log"), "a")
        proc = subprocess.Popen(cmd, cwd=self.root, stdout=log, stderr=subprocess.STDOUT)
        began = None
        try:
            while proc.poll() is None:
                time.sleep(TICK_S)
                if began is None and self.training_started(run):
                    began = time.time()
                done = trained + (time.time() - began if began else 0)
                if began:
                    write_atomically(trained_file, f"{int(done)}\n")
                self.progress(run, "training" if began else "recording B_d", done, self.budget_s)
        except KeyboardInterrupt:
            proc.send_signal(signal.SIGINT)  # run_local.sh: final checkpoint, clean stop
            proc.wait()
            raise
        if proc.returncode != 0:
            raise RuntimeError(f"run {run.id}: run_local.sh exited {proc.returncode} "
                               f"(see {self.run_dir(run)}/run_local.log and logs/)")
        write_atomically(trained_file, f"{self.budget_s}\n")

    def training_started(self, run):
        """The learner has written its first metrics line."""
        path = os.path.join(self.run_dir(run), "metrics.jsonl")
        return os.path.exists(path) and os.path.getsize(path) > 0

    def evaluate(self, run):
        """Both suites of the run in parallel (one process each)."""
        run_dir = self.run_dir(run)
        procs = []
        for suite in run.suites:
            out = open(os.path.join(run_dir, f"eval_{suite}.txt"), "w")
            cmd = [os.path.join(self.build, "tools", "evaluate"),
                   "--checkpoint", os.path.join(run_dir, "checkpoint"),
                   "--config", os.path.join(run_dir, "config", "default.yaml"),
                   "--train-config", os.path.join(run_dir, "config", "train.yaml"),
                   "--suites", suite, "--episodes", str(self.episodes)]
            procs.append((suite, subprocess.Popen(cmd, cwd=self.root, stdout=out,
                                                  stderr=subprocess.STDOUT)))
        figures = {}
        for suite, proc in procs:
            self.progress(run, f"scoring {','.join(run.suites)}", 0, 0)
            if proc.wait() != 0:
                raise RuntimeError(f"run {run.id}: evaluate {suite} failed "
                                   f"(see {run_dir}/eval_{suite}.txt)")
            figures.update(last_json(os.path.join(run_dir, f"eval_{suite}.txt")))
        return figures

    def finish(self, run, figures, commit):
        run_dir = self.run_dir(run)
        counts = curves.final_counts(os.path.join(run_dir, "metrics.jsonl"))
        result = {"id": run.id, "method": run.method, "profile": run.profile,
                  "objects": run.objects, "targets": run.targets, "seed": run.seed,
                  "alg1": run.alg1, "extra": run.extra, "budget_min": self.budget_s / 60,
                  "actors": self.actors, "episodes_per_suite": self.episodes,
                  "commit": commit, "finished": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                  **counts, "eval": figures,
                  "curve": curves.curve(run_dir, run.suites)}
        os.makedirs(os.path.dirname(self.result_path(run)), exist_ok=True)
        write_atomically(self.result_path(run), json.dumps(result, indent=1) + "\n")

    def run(self, run, commit):
        self.train(run)
        self.finish(run, self.evaluate(run), commit)


def last_json(path):
    with open(path) as f:
        lines = [l for l in f if l.startswith("{")]
    if not lines:
        raise RuntimeError(f"{path}: no JSON line")
    return json.loads(lines[-1])
