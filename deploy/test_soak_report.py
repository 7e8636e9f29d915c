"""deploy/soak_report.py on a hand-made run directory (ctest soak_report_test)."""
import json
import os
import random
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))


class SoakReportTest(unittest.TestCase):
    def test_memory_stalls_and_counts(self):
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "soak"))
            os.makedirs(os.path.join(d, "logs"))
            with open(os.path.join(d, "soak", "rss.tsv"), "w") as f:
                for t, kb in ((0, 1000), (50, 2000), (100, 2100)):  # second half 2000 -> 2100
                    f.write(f"{t} learner 11 {kb}\n")
                f.write("0 actor0 12 500\n100 actor0 12 500\n")
                # Swings with no trend: the end samples alone would say +100%.
                rng = random.Random(5)
                swings = [1000] + [rng.randint(1000, 2000) for _ in range(99)] + [2000]
                for t, kb in enumerate(swings):
                    f.write(f"{t} evaluator 13 {kb}\n")
            rows = [(0, "learner", 0, 0), (1, "learner", 0, 0), (2, "learner", 0, 10),
                    (3, "learner", 0, 20), (9, "learner", 0, 20), (10, "learner", 0, 30),
                    (0, "actor", 0, 1), (1, "actor", 0, 2), (4, "actor", 0, 3),
                    (0, "actor", 1, 4), (1, "actor", 1, 5), (2, "actor", 1, 5), (3, "actor", 1, 5),
                    (4, "actor", 1, 5), (5, "actor", 1, 5), (6, "actor", 1, 6)]
            # actor1's expert steps (t: count): its env steps alone would stall 5 s
            expert = {2: 1, 3: 2, 4: 3, 5: 4, 6: 4}
            with open(os.path.join(d, "soak", "status.jsonl"), "w") as f:
                for t, proc, i, v in rows:
                    values = {"updates": v} if proc == "learner" else {"env_steps": v}
                    if proc == "actor" and i == 1:
                        values["expert_steps"] = expert.get(t, 0)
                    f.write(json.dumps({"t": t, "process": proc, "id": i, "incarnation": "7",
                                        "uptime_s": t, "values": values}) + "\n")
                f.write(json.dumps({"t": 11, "process": "actor", "id": 0, "incarnation": "8",
                                    "uptime_s": 0, "values": {"env_steps": 3}}) + "\n")
                f.write('{"t": 12, "proc')  # cut by the stop
            with open(os.path.join(d, "logs", "actor0.log"), "w") as f:
                f.write("actor0: stopping after 3 episodes; published 40 transitions in 2 batches\n")
            with open(os.path.join(d, "logs", "replay.log"), "w") as f:
                f.write("replay: received from actor 0: 38 transitions in 2 batches\n"
                        "replay: lost batches 1, duplicates 0, rejected transitions 0\n")
            out = subprocess.run([sys.executable, os.path.join(HERE, "soak_report.py"), d,
                                  "--actors", "1"], capture_output=True, text=True, check=True)
        r = json.loads(out.stdout.strip().splitlines()[-1])
        self.assertEqual(r["memory"]["learner"], {"peak_rss_mb": 2.1, "second_half_growth_pct": 5.0,
                                                  "second_half_growth_lsq_pct": 5.0})
        self.assertLess(abs(r["memory"]["evaluator"]["second_half_growth_pct"]), 10.0)
        self.assertEqual(r["learner_longest_stall_s"], 7.0)  # 20 from t=3 to 30 at t=10
        # actor0: 3 s from t=1 to 4; actor1 moves every second with its expert steps
        self.assertEqual(r["actor_longest_stall_s"], 3.0)
        self.assertEqual(r["restarts"]["actor0"], 1)
        self.assertEqual(r["transitions"], {"published": 40, "received": 38, "lost_batches": 1,
                                            "duplicate_batches": 0})


class GrowthTest(unittest.TestCase):
    def test_level_switches_are_no_growth_and_a_climb_is(self):
        sys.path.insert(0, HERE)
        import soak_report
        rng = random.Random(7)
        # A 1000 kB floor with 25% of samples a level higher, the last 15 all high.
        levels = [(t, 1000 + (500 if rng.random() < 0.25 or t >= 185 else 0)) for t in range(200)]
        self.assertGreater(soak_report.trend_growth_pct(levels, 100), 15.0)
        self.assertLess(abs(soak_report.robust_growth_pct(levels, 100)), 1.0)
        # The same switches on a floor that climbs 10% over the second half.
        climb = [(t, kb + (t - 100) if t >= 100 else kb) for t, kb in levels]
        self.assertAlmostEqual(soak_report.robust_growth_pct(climb, 100), 9.9, delta=1.0)


if __name__ == "__main__":
    unittest.main()
