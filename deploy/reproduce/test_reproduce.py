"""deploy/reproduce.sh's logic without training: the plan, the generated
configs (read back by build/tools/check_config, as the processes read
them), the curves, the tables and the figure from hand-made results.
Run: python3 deploy/reproduce/test_reproduce.py BUILD_DIR (ctest does)."""
import io
import json
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import configs  # noqa: E402
import curves  # noqa: E402
import report  # noqa: E402
import scoring  # noqa: E402
from plan import Run, plan  # noqa: E402
from progress import Progress, scoring_minutes  # noqa: E402
from runner import Runner  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.join(ROOT, "build")


class PlanTest(unittest.TestCase):
    def test_every_table_once_in_profile_then_count_order(self):
        runs = plan(("table1", "table2", "fig4"), seeds=2, seeds_small=1)
        ids = [r.id for r in runs]
        self.assertEqual(len(ids), len(set(ids)))
        # Table 1: 6 methods x (1 + 1 + 2 seeds) = 24; Table 2: 2 profiles x 2
        # seeds x 4 cells = 16, of which the 4 with both on are Table 1's.
        self.assertEqual(len(runs), 24 + 16 - 4)
        self.assertIn(Run("ours", "paper", 9, 2, True, True), runs)
        self.assertNotIn(Run("pdqn", "ours", 9, 1, False, True), runs)  # baselines: paper profile
        profiles = [r.profile for r in runs]
        self.assertEqual(profiles, sorted(profiles, key=("paper", "ours").index))

    def test_table3_alone_needs_table1s_nine_object_runs(self):
        runs = plan(("table3",), seeds=2, seeds_small=1)
        self.assertEqual({r.objects for r in runs}, {9})
        self.assertEqual(len(runs), 6 * 2)  # six methods (ours in two profiles), two seeds
        self.assertEqual(len(plan(("table1", "table3"))), len(plan(("table1",))))

    def test_figure_alone_needs_the_six_object_runs(self):
        runs = plan(("fig4",), seeds=2, seeds_small=1)
        self.assertEqual({r.objects for r in runs}, {6})
        self.assertEqual(len(runs), 6)


class ConfigTest(unittest.TestCase):
    def check(self, run, expected):
        with tempfile.TemporaryDirectory() as d:
            paths = configs.write_configs(ROOT, run, os.path.join(d, run.id), os.path.join(d, "demos"))
            out = subprocess.run([os.path.join(BUILD, "tools", "check_config"),
                                  "--config", paths["default.yaml"],
                                  "--train-config", paths["train.yaml"],
                                  "--cluster-config", paths["cluster.yaml"]],
                                 capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        for line in expected:
            self.assertIn(line, out.stdout)

    def test_a_baseline_in_the_paper_profile(self):
        self.check(Run("pdqn", "paper", 6, 3, False, True),
                   ["seed: 3", "keep_on_table: false", "extra_reading: toward_t1",
                    "fall_penalty: 0", "algorithm: pdqn", "lookahead: 0", "algorithm1: false",
                    "  objects: 6", "  targets: 2", 'suites: ["r6", "c6"]',
                    f"demo_seed: {configs.DEMO_SEED}"])

    def test_ours_in_our_defaults_without_the_extra_reward(self):
        self.check(Run("ours", "ours", 3, 1, True, False),
                   ["keep_on_table: true", "extra: false", "fall_penalty: 15",
                    "algorithm: ours", "lookahead: 9", "max_objects: 3", "algorithm1: true",
                    "ours_n3_noer.replay"])


def jsonl(path, rows):
    with open(path, "w") as f:
        for r in rows:
            f.write(json.dumps(r) + "\n")
        f.write('{"type": "upd')  # a line cut by a kill


class CurveTest(unittest.TestCase):
    def test_points_at_each_evaluation_with_stops_left_out(self):
        with tempfile.TemporaryDirectory() as d:
            jsonl(os.path.join(d, "metrics.jsonl"), [
                {"type": "update", "updates": 0, "env_steps": 0, "time": 1000},
                {"type": "update", "updates": 100, "env_steps": 50, "time": 1060},
                {"type": "update", "updates": 200, "env_steps": 100, "time": 5000},  # resumed
                {"type": "update", "updates": 300, "env_steps": 150, "time": 5060}])
            jsonl(os.path.join(d, "evals.jsonl"), [
                {"type": "eval", "weights_version": 1, "updates": 50, "suite": "r6",
                 "success_rate": 0.25},
                {"type": "eval", "weights_version": 1, "updates": 50, "suite": "c6",
                 "success_rate": 0.5},
                {"type": "eval", "weights_version": 2, "updates": 300, "suite": "r6",
                 "success_rate": 1.0},
                {"type": "eval", "weights_version": 2, "updates": 300, "suite": "r9",
                 "success_rate": 0.0}])
            c = curves.curve(d, ("r6", "c6"))
            counts = curves.final_counts(os.path.join(d, "metrics.jsonl"))
        self.assertEqual(len(c), 2)
        self.assertEqual(c[0], {"updates": 50, "success_r6": 25.0, "success_c6": 50.0,
                                "env_steps": 25, "minutes": 0.5})
        self.assertEqual(c[1]["minutes"], 2.0)  # the 3940 s stop is not training
        self.assertNotIn("success_r9", c[1])
        self.assertEqual(counts["env_steps"], 150)


def read(path):
    with open(path) as f:
        return f.read()


def result(run, success, actions, curve=()):
    return {"id": run.id, "method": run.method, "profile": run.profile, "objects": run.objects,
            "seed": run.seed, "alg1": run.alg1, "extra": run.extra, "budget_min": 30,
            "commit": "abcdef0123456", "curve": list(curve), "wall_min": 45,
            "eval": {f"success_r{run.objects}": success, f"actions_r{run.objects}": actions,
                     f"success_c{run.objects}": success - 10,
                     f"actions_c{run.objects}": actions + 1,
                     f"actions_success_r{run.objects}": actions - 1}}


class Table3RunnerTest(unittest.TestCase):
    def test_a_finished_nine_object_run_without_table3_gets_it_from_its_checkpoint(self):
        nine, six = Run("qtd3", "paper", 9, 1, False, True), Run("qtd3", "paper", 6, 1, False, True)
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "results", "runs"))
            for r in (nine, six):
                with open(os.path.join(d, "results", "runs", r.id + ".json"), "w") as f:
                    json.dump(result(r, 50, 9.0), f)
            runner = Runner(ROOT, os.path.join(d, "work"), os.path.join(d, "results"), 60, 2, 100,
                            lambda *a: None, 0, bridge_episodes=20)
            self.assertTrue(runner.needs_table3(nine))
            self.assertFalse(runner.needs_table3(six))  # Table 3 is at nine objects
            with self.assertRaisesRegex(RuntimeError, "needs its checkpoint, which is gone"):
                runner.add_table3(nine)
            without = Runner(ROOT, d, os.path.join(d, "results"), 60, 2, 100, None, 0)
            self.assertFalse(without.needs_table3(nine))  # not asked for


class ReportTest(unittest.TestCase):
    def test_tables_and_figure_from_finished_runs(self):
        planned = plan(("table1", "table2", "fig4", "table3"))
        curve = [{"updates": u, "env_steps": 10 * u, "minutes": u / 50, "success_r6": u / 10}
                 for u in range(0, 1001, 100)]
        done = [result(Run("ours", "paper", 9, 1, True, True), 80, 7.0),
                result(Run("ours", "paper", 9, 2, True, True), 90, 6.0),
                result(Run("pdqn", "paper", 6, 1, False, True), 40, 9.0, curve),
                result(Run("ours", "ours", 6, 1, True, True), 95, 4.0, curve)]
        for r, bridge, evaluator in ((done[0], 70, 80), (done[1], 80, 84)):
            r["table3"] = {"episodes": 20,
                           "bridge": {"success_r9": bridge, "success_c9": bridge - 10,
                                      "actions_r9": 7.0, "actions_c9": 8.0, "success_n9": 60,
                                      "ends_r9": {"success": 14, "refused": 6},
                                      "ends_c9": {"success": 12, "step_limit": 8}},
                           "evaluator": {"success_r9": evaluator, "success_c9": evaluator,
                                         "actions_r9": 6.0, "actions_c9": 7.0, "success_n9": 70}}
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "runs"))
            for r in done:
                with open(os.path.join(d, "runs", r["id"] + ".json"), "w") as f:
                    json.dump(r, f)
            paths = report.write(d, planned, ("table1", "table2", "fig4", "table3"))
            t1, t2, t3 = (read(os.path.join(d, f"table{i}.md")) for i in (1, 2, 3))
            png = os.path.getsize(os.path.join(d, "fig4.png"))
        self.assertEqual(len(paths), 4)
        self.assertIn(f"Runs done: 4 of {len(planned)} planned", t1)
        self.assertIn("(B_d recordings, training, scoring): 3.0 h.", t1)  # 4 x 45 min
        self.assertIn("| Ours (paper profile) | - [98.8] | - [91.2] | 85.0 ±5.0 (n=2) [80.4] |", t1)
        self.assertIn("| P-DQN | - [91.2] | 40.0 [46.8] |", t1)
        self.assertIn("| paper | w/ | w/ | 85.0 ±5.0 (n=2) [80.4] | 75.0 ±5.0 (n=2) [77.8] | "
                      "6.5 ±0.5 (n=2) [6.8] | 7.5 ±0.5 (n=2) [7.3] |", t2)
        self.assertGreater(png, 10000)
        # bridge r9+c9 65 and 75, evaluator 80 and 84: gaps 15 and 9
        self.assertIn("| Ours (paper profile) | 70.0 ±5.0 (n=2) [82.3] | 82.0 ±2.0 (n=2) | "
                      "12.0 ±3.0 (n=2) | 15.0 ±0.0 (n=2) | 7.5 ±0.0 (n=2) [5.6] | 6.5 ±0.0 (n=2) | "
                      "60.0 ±0.0 (n=2) [76.5] | 70.0 ±0.0 (n=2) |", t3)
        self.assertIn("| P-DQN | - [23.5] | - | - | - | - [11.9] | - | - | - |", t3)
        self.assertIn("Runs done: 2 of 12 planned", t3)

    def test_a_mean_over_successful_episodes_leaves_out_runs_without_one(self):
        runs = [result(Run("ours", "paper", 9, 1, True, True), 0, 1.0),
                result(Run("ours", "paper", 9, 2, True, True), 10, 7.0)]
        runs[0]["eval"]["actions_success_r9"] = 0.0  # what evaluate writes with no success
        self.assertEqual(report.cell(runs, "actions_success_r9"),
                         "6.0 (1 of 2 seeds had a success)")
        self.assertEqual(report.cell(runs[:1], "actions_success_r9"), "no success")
        self.assertEqual(report.cell(runs, "actions_r9"), "4.0 ±3.0 (n=2)")
        self.assertEqual(report.cell([], "actions_success_r9"), "-")


class ScoringTest(unittest.TestCase):
    def test_parts_cover_each_suite_once_interleaved(self):
        parts = scoring.parts(["r9", "c9"], 100, lambda suite: 100)
        self.assertEqual(parts[:4], [("r9", 0, 25), ("c9", 0, 25), ("r9", 25, 25), ("c9", 25, 25)])
        for suite in ("r9", "c9"):
            mine = [(first, n) for s, first, n in parts if s == suite]
            self.assertEqual(sum(n for _, n in mine), 100)
            self.assertEqual([first for first, _ in mine], [0, 25, 50, 75])
        # fewer scenes than asked, and fewer than parts
        self.assertEqual(scoring.parts(["n9"], 100, lambda suite: 10)[-1], ("n9", 7, 3))
        self.assertEqual(scoring.parts(["r3"], 2, lambda suite: 100), [("r3", 0, 1), ("r3", 1, 1)])

    def test_merged_parts_read_as_one_pass(self):
        def part(n, wins, actions, win_actions):
            return {"episodes_c9": n, "successes_c9": wins, "action_sum_c9": actions,
                    "success_action_sum_c9": win_actions}
        got = scoring.merged("c9", [part(25, 24, 170, 150), part(25, 25, 160, 160),
                                    part(25, 23, 181, 140), part(25, 25, 150, 150)])
        # 97 of 100 succeeded in 600 of 661 actions: evaluate prints 97.0, 6.61, 6.19
        self.assertEqual(got["success_c9"], 97.0)
        self.assertEqual(got["actions_c9"], 6.61)
        self.assertEqual(got["actions_success_c9"], 6.19)
        self.assertEqual(got["episodes_c9"], 100)
        none = scoring.merged("c9", [part(3, 0, 3, 0)])
        self.assertEqual((none["success_c9"], none["actions_success_c9"]), (0.0, 0.0))

    def test_a_failed_part_names_its_log_and_starts_no_more(self):
        with tempfile.TemporaryDirectory() as d:
            ok = [sys.executable, "-c", "print('{\"x\": 1}')"]
            bad = [sys.executable, "-c", "import sys; sys.exit(3)"]
            logs = [os.path.join(d, f"{i}.txt") for i in range(3)]
            got = scoring.run_parts([("a", ok, logs[0]), ("b", ok, logs[1])], 2, d)
            self.assertEqual(got, {"a": {"x": 1}, "b": {"x": 1}})
            with self.assertRaisesRegex(RuntimeError, "1.txt"):
                scoring.run_parts([("a", bad, logs[1]), ("b", ok, logs[2])], 1, d)
            self.assertFalse(os.path.exists(logs[2]))


class ProgressTest(unittest.TestCase):
    def test_time_left_counts_scoring_timed_by_finished_runs_of_the_same_kind(self):
        timed = Run("pdqn", "paper", 9, 1, False, True)
        untimed = Run("qtd3", "paper", 9, 1, False, True)  # finished before score_min
        now = Run("mpdqn", "paper", 9, 1, False, True)
        six, ours = Run("pdqn", "paper", 6, 1, False, True), Run("ours", "ours", 9, 1, True, True)
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "runs"))
            for r, extra in ((timed, {"score_min": 2.0}), (untimed, {})):
                with open(os.path.join(d, "runs", r.id + ".json"), "w") as f:
                    json.dump(dict(result(r, 50, 9.0), **extra), f)
            runner = Runner(ROOT, d, d, 1800, 2, 100, None)
            planned = [timed, untimed, now, six, ours]
            scoring = scoring_minutes(runner, planned)
            self.assertEqual(scoring, {("paper", 9): 2.0})
            out = io.StringIO()
            progress = Progress(planned, [now, six, ours], 30, scoring, out=out)
            hours, not_timed = progress.left(600, 1800)  # 20 min of training left, then scoring 2
            self.assertAlmostEqual(hours, (20 + 2 + 30 + 30) / 60)
            self.assertEqual(not_timed, 2)  # six objects, and our profile's default act
            progress(now, "training", 600, 1800)
            self.assertIn("run 1/3 (5 planned) mpdqn_paper_n9_noalg1_er_s1: training 10.0/30 min; "
                          "left about 1.4 h and the scoring of 2 runs of kinds not yet timed",
                          out.getvalue())
            progress.index, progress.scoring = 2, {("ours", 9): 55.0}
            self.assertEqual(progress.left(0, 1800), ((30 + 55) / 60, 0))
            self.assertNotIn("not yet timed", progress.line(ours, "training", 0, 1800))


if __name__ == "__main__":
    if len(sys.argv) > 1 and not sys.argv[1].startswith("-"):
        BUILD = sys.argv.pop(1)
    unittest.main()
