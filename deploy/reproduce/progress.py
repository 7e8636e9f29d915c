"""The campaign's progress line: which run, how far, the estimated time left.

The time left is each pending run's training budget plus the minutes that
finished runs of its profile and object count took to score (tools/evaluate
on its suites, and Table 3's pass through the bridge at nine objects); a
run whose kind has no timed scoring yet is counted, not guessed: the
default act of our profile is a look-ahead costing seconds per action, so
its scoring is far longer than the paper profile's."""
import json
import sys


def scoring_minutes(runner, runs):
    """{(profile, objects): mean score_min over its finished runs that recorded one}."""
    seen = {}
    for r in runs:
        if not runner.done(r):
            continue
        with open(runner.result_path(r)) as f:
            minutes = json.load(f).get("score_min")
        if minutes is not None:
            seen.setdefault((r.profile, r.objects), []).append(minutes)
    return {kind: sum(m) / len(m) for kind, m in seen.items()}


class Progress:
    """One line on stderr, rewritten in place: progress(run, phase, done_s, total_s)."""

    def __init__(self, runs, pending, budget_min, scoring, out=sys.stderr):
        self.runs, self.pending, self.budget_min = runs, pending, budget_min
        self.scoring = scoring  # scoring_minutes(...), refreshed as runs finish
        self.index = 0
        self.out = out

    def left(self, done_s, total_s):
        """(hours left, how many runs' scoring is not yet timed), from run `index` on."""
        minutes, untimed = max(0.0, (total_s - done_s) / 60), 0
        for i, run in enumerate(self.pending[self.index:]):
            if i > 0:
                minutes += self.budget_min
            score = self.scoring.get((run.profile, run.objects))
            if score is None:
                untimed += 1
            else:
                minutes += score
        return minutes / 60, untimed

    def line(self, run, phase, done_s, total_s):
        hours, untimed = self.left(done_s, total_s)
        far = f" {done_s / 60:.1f}/{total_s / 60:.0f} min" if total_s else ""
        more = f" and the scoring of {untimed} runs of kinds not yet timed" if untimed else ""
        return (f"reproduce: run {self.index + 1}/{len(self.pending)} ({len(self.runs)} planned) "
                f"{run.id}: {phase}{far}; left about {hours:.1f} h{more}")

    def __call__(self, run, phase, done_s, total_s):
        self.out.write(f"\r{self.line(run, phase, done_s, total_s)}\x1b[K")
        self.out.flush()
