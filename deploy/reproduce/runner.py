"""Trains one run with deploy/run_local.sh, resumably, then scores it.

A run's folder (runs/reproduce/<id>/) holds the cluster's run directory and
`trained_s`, the training seconds done so far, updated every few seconds:
an interrupted run resumes from its last checkpoint for the rest of its
budget. A finished run leaves results/runs/<id>.json (committed with the
code, so later sessions never train it again). For Table 3 a nine-object
run's weights also go through the robot bridge in the simulated lab; a run
finished before that was asked gets it while its checkpoint is still here.
"""
import json
import os
import signal
import subprocess
import sys
import time

import yaml

from configs import write_configs
import curves
import scoring
from scoring import last_json

TICK_S = 5
TABLE3_SUITES = "r9,c9,n9"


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
    def __init__(self, root, work, results, budget_s, actors, episodes, progress, domain=0,
                 bridge_episodes=0):
        self.root, self.work, self.results, self.domain = root, work, results, domain
        self.budget_s, self.actors, self.episodes = budget_s, actors, episodes
        self.bridge_episodes = bridge_episodes  # Table 3's scenes per suite; 0: no Table 3
        self.progress = progress  # progress(run, phase, done_s, total_s)
        self.build = os.environ.get("FLATSLIDE_BUILD_DIR", os.path.join(root, "build"))

    def result_path(self, run):
        return os.path.join(self.results, "runs", run.id + ".json")

    def done(self, run):
        return os.path.exists(self.result_path(run))

    def needs_table3(self, run):
        """A finished nine-object run without Table 3's figures (asked for)."""
        if not self.bridge_episodes or run.objects != 9 or not self.done(run):
            return False
        with open(self.result_path(run)) as f:
            return "table3" not in json.load(f)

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

    def wall_s(self, run):
        """Machine seconds spent on the run so far, earlier attempts included."""
        return self.wall_before + time.time() - self.began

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
                write_atomically(os.path.join(self.run_dir(run), "wall_s"),
                                 f"{int(self.wall_s(run))}\n")
                self.progress(run, "training" if began else "recording B_d", done, self.budget_s)
        except KeyboardInterrupt:
            # TERM, not INT: a job started in the background by a shell has
            # INT ignored, and run_local.sh stops alike on both (final
            # checkpoint, or the recording of B_d cut short).
            proc.send_signal(signal.SIGTERM)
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
        """The run's suites in parts on the campaign's cores (scoring.py);
        eval_<suite>.txt gets each part's lines and the suite's JSON line."""
        run_dir = self.run_dir(run)
        base = [os.path.join(self.build, "tools", "evaluate"),
                "--checkpoint", os.path.join(run_dir, "checkpoint"),
                "--config", os.path.join(run_dir, "config", "default.yaml"),
                "--train-config", os.path.join(run_dir, "config", "train.yaml")]
        commands = [((suite, first), base + ["--suites", suite, "--from", str(first),
                                             "--episodes", str(n)],
                     os.path.join(run_dir, f"eval_{suite}_from{first}.txt"))
                    for suite, first, n in scoring.parts(run.suites, self.episodes,
                                                         self.scenes_in)]
        phase = f"scoring {','.join(run.suites)}"
        got = scoring.run_parts(commands, self.actors, self.root,
                                lambda: self.progress(run, phase, 0, 0))
        figures = {}
        for suite in run.suites:
            mine = [(key, log) for key, _, log in commands if key[0] == suite]
            suite_figures = {"policy": got[mine[0][0]]["policy"],
                             **scoring.merged(suite, [got[key] for key, _ in mine])}
            with open(os.path.join(run_dir, f"eval_{suite}.txt"), "w") as out:
                for _, log in mine:
                    with open(log) as part:
                        out.write(part.read())
                    os.remove(log)
                out.write(json.dumps(suite_figures) + "\n")
            figures.update(suite_figures)
        return figures

    def scenes_in(self, suite):
        with open(os.path.join(self.root, "deploy", "suites", suite + ".yaml")) as f:
            return len(yaml.load(f, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))["scenes"])

    def through_bridge(self, run):
        """Table 3 without a robot: the run's weights driven by the robot
        bridge in the simulated lab (rendered camera, perception, the fake
        UR3) and by tools/evaluate on the same first scenes of r9, c9 and
        the novel-object n9, both at once (one process each)."""
        run_dir = self.run_dir(run)
        checkpoint = os.path.join(run_dir, "checkpoint")
        if not os.path.isdir(checkpoint):
            raise RuntimeError(f"run {run.id}: Table 3 needs its checkpoint, which is gone "
                               f"({checkpoint}); remove {self.result_path(run)} to train it again")
        # The run's own settings, so that an edit of deploy/config/ while a
        # campaign runs changes none of its runs.
        config = os.path.join(run_dir, "config")
        world = ["--config", os.path.join(config, "default.yaml"),
                 "--train-config", os.path.join(config, "train.yaml")]
        n = str(self.bridge_episodes)
        jobs = {
            "bridge": [os.path.join(self.build, "robot_bridge", "robot_bridge"), "--sim", "1",
                       "--checkpoint", checkpoint, *world,
                       "--cluster-config", os.path.join(config, "cluster.yaml"),
                       "--suites", TABLE3_SUITES,
                       "--episodes", n, "--pictures", "0",
                       "--run-dir", os.path.join(run_dir, "table3")],
            "evaluator": [os.path.join(self.build, "tools", "evaluate"), "--checkpoint", checkpoint,
                          *world, "--suites", TABLE3_SUITES, "--episodes", n]}
        procs = {}
        for name, cmd in jobs.items():
            with open(os.path.join(run_dir, f"table3_{name}.txt"), "w") as out:
                procs[name] = subprocess.Popen(cmd, cwd=self.root, stdout=out,
                                               stderr=subprocess.STDOUT)
        self.progress(run, "through the bridge (Table 3)", 0, 0)
        figures = {"episodes": self.bridge_episodes}
        for name, proc in procs.items():
            if proc.wait() != 0:
                raise RuntimeError(f"run {run.id}: Table 3's {name} failed "
                                   f"(see {run_dir}/table3_{name}.txt)")
            figures[name] = last_json(os.path.join(run_dir, f"table3_{name}.txt"))
        return figures

    def add_table3(self, run):
        """Table 3's figures into a finished run's result."""
        with open(self.result_path(run)) as f:
            result = json.load(f)
        result["table3"] = self.through_bridge(run)
        write_atomically(self.result_path(run), json.dumps(result, indent=1) + "\n")

    def finish(self, run, figures, commit, table3=None, score_min=None):
        run_dir = self.run_dir(run)
        counts = curves.final_counts(os.path.join(run_dir, "metrics.jsonl"))
        result = {"id": run.id, "method": run.method, "profile": run.profile,
                  "objects": run.objects, "targets": run.targets, "seed": run.seed,
                  "alg1": run.alg1, "extra": run.extra, "budget_min": self.budget_s / 60,
                  "actors": self.actors, "episodes_per_suite": self.episodes,
                  "commit": commit, "finished": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                  "wall_min": round(self.wall_s(run) / 60, 1),  # recording, training, scoring
                  **counts, "eval": figures,
                  "curve": curves.curve(run_dir, run.suites)}
        if table3 is not None:
            result["table3"] = table3
        if score_min is not None:
            result["score_min"] = round(score_min, 1)  # evaluate's suites and Table 3's bridge pass
        os.makedirs(os.path.dirname(self.result_path(run)), exist_ok=True)
        write_atomically(self.result_path(run), json.dumps(result, indent=1) + "\n")

    def run(self, run, commit):
        os.makedirs(self.run_dir(run), exist_ok=True)
        self.began = time.time()
        self.wall_before = read_int(os.path.join(self.run_dir(run), "wall_s"))
        self.train(run)
        scoring_began = time.time()
        figures = self.evaluate(run)
        table3 = self.through_bridge(run) if self.bridge_episodes and run.objects == 9 else None
        self.finish(run, figures, commit, table3, (time.time() - scoring_began) / 60)
