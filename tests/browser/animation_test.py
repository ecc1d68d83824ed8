"""`solwave animate` in a real browser: headless Chromium loads the page from
a file with the network off, and the page is worked by keyboard and mouse
as a person would, then checked by its screenshots' pixels.

The expected positions come from the gfortran build's printout of Figure 6's
deck (golden/gfortran/fig06.out), not from solwave's own output.

Environment: SOLWAVE (the command), CHROMIUM (the browser, or empty),
SOLWAVE_SOURCE_DIR, SOLWAVE_WORK_DIR (where pages are written). Exit status
77 (a skip for ctest) when there is no Chromium.
"""

import os
import re
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from chromium import Chromium  # noqa: E402

SOLWAVE = os.environ.get("SOLWAVE", "")
CHROMIUM = os.environ.get("CHROMIUM", "")
SOURCE = os.environ.get("SOLWAVE_SOURCE_DIR", "")
WORK = os.environ.get("SOLWAVE_WORK_DIR", "")

# Figure 6's deck prints every fifth timestep from 0 to 300.
FIG06_FRAMES = 61
DARK = 300  # r + g + b below this: ink, not paper or the grey axis


def printout_tables(path):
    """{timestep: [y of P0 .. P_N-1]} of a printout's first run."""
    tables, current = {}, None
    with open(path) as f:
        for line in f:
            m = re.match(r"\s*TIMESTEP=\s*(\d+)", line)
            if m:
                k = int(m.group(1))
                if k in tables:
                    break  # a second run
                current = tables.setdefault(k, [])
                continue
            if current is not None:
                fields = line.split()
                try:
                    current.extend(float(v) for v in fields)
                except ValueError:
                    current = None
                if not fields:
                    current = None
    return tables


def animate(args, out):
    subprocess.run([SOLWAVE, "animate", *args, "-o", out], check=True)
    return out


def ink_columns(shot, left, top, right, bottom):
    """For each column x in [left, right), the topmost row of ink in
    [top, bottom), or None."""
    _, _, rows = shot
    tops = {}
    for x in range(left, right):
        tops[x] = None
        for y in range(top, bottom):
            if sum(rows[y][x]) < DARK:
                tops[x] = y
                break
    return tops


class Page(unittest.TestCase):
    """One browser for each class; its page loaded by setUpClass."""

    page = None

    @classmethod
    def setUpClass(cls):
        cls.browser = Chromium(CHROMIUM)
        cls.url = cls.browser.load(cls.page)
        cls.layout = cls.browser.evaluate("window.solwaveAnimation.layout")

    @classmethod
    def tearDownClass(cls):
        cls.browser.close()

    def frame(self):
        return int(self.browser.evaluate("document.body.getAttribute('data-frame')"))

    def playing(self):
        return self.browser.evaluate("document.body.getAttribute('data-playing')") == "1"

    def label(self):
        return self.browser.evaluate("document.getElementById('frame-label').textContent")

    def canvas_shot(self):
        r = self.browser.rect("#string")
        return self.browser.screenshot(r)

    def go_home(self):
        self.browser.key("Home")
        self.assertEqual(self.frame(), 0)


class Figure6(Page):
    page = None

    @classmethod
    def setUpClass(cls):
        cls.page = animate([os.path.join(SOURCE, "decks", "fig06.deck")],
                           os.path.join(WORK, "fig06.html"))
        cls.tables = printout_tables(os.path.join(SOURCE, "golden", "gfortran", "fig06.out"))
        super().setUpClass()

    def test_loads_offline_without_errors(self):
        self.assertEqual(self.browser.errors(), [])
        # The page itself, and nothing else, not even a data: font.
        self.assertEqual(self.browser.requests(), [self.url])
        self.assertEqual(self.browser.evaluate("window.solwaveAnimation.count"), FIG06_FRAMES)

    def test_small(self):
        size = os.path.getsize(self.page)
        print("\nmeasured: Figure 6's animation (61 frames of 101 particles) is %d bytes" % size)
        self.assertLess(size, 200 * 1024)

    def test_axes_are_the_printouts(self):
        # The x axis spans P0 .. P100 at DX = .02; the y scale holds every
        # printed y of every frame, and is the same on each.
        self.assertEqual((self.layout["xMin"], self.layout["xMax"]), (0, 2))
        ys = [y for table in self.tables.values() for y in table]
        self.assertEqual(len(self.tables), FIG06_FRAMES)
        self.assertLessEqual(self.layout["yLow"], min(ys))
        self.assertGreaterEqual(self.layout["yHigh"], max(ys))
        self.assertLess(self.layout["yHigh"] - max(ys), 0.25)

    def test_crest_of_the_merged_wave_at_t215(self):
        self.go_home()
        for _ in range(43):  # frame 43 is timestep 215
            self.browser.key("ArrowRight")
        self.assertEqual(self.frame(), 43)
        self.assertIn("timestep 215", self.label())
        self.assertIn("t = 0.215", self.label())
        y = self.tables[215]
        crest = max(range(len(y)), key=lambda i: y[i])
        self.assertEqual(crest, 50)  # the merged wave stands at mid-string
        L = self.layout
        x_px = L["left"] + (crest * 0.02 - L["xMin"]) / (L["xMax"] - L["xMin"]) * L["width"]
        y_px = L["top"] + (L["yHigh"] - y[crest]) / (L["yHigh"] - L["yLow"]) * L["height"]
        shot = self.canvas_shot()
        tops = ink_columns(shot, int(L["left"]) + 2, int(L["top"]) + 2,
                           int(L["left"] + L["width"]) - 2, int(L["top"] + L["height"]) - 2)
        highest = min(t for t in tops.values() if t is not None)
        columns = [x for x, t in tops.items() if t == highest]
        found_x = sum(columns) / len(columns)
        # The crest's dot reaches DOT px above the point.
        self.assertLessEqual(abs(found_x - x_px), 2, (found_x, x_px))
        self.assertLessEqual(abs(highest - (y_px - L["dot"])), 2, (highest, y_px))

    def test_arrows_step_both_ways(self):
        self.go_home()
        self.browser.key("ArrowRight")
        self.browser.key("ArrowRight")
        self.browser.key("ArrowLeft")
        self.assertEqual(self.frame(), 1)
        self.assertIn("timestep 5 ", self.label())
        self.browser.key("ArrowLeft")
        self.browser.key("ArrowLeft")  # stays at the first frame
        self.assertEqual(self.frame(), 0)

    def test_slider_reaches_the_last_frame(self):
        self.go_home()
        r = self.browser.rect("#slider")
        self.browser.click(r["x"] + r["width"] - 1, r["y"] + r["height"] / 2)
        self.assertEqual(self.frame(), FIG06_FRAMES - 1)
        self.assertIn("timestep 300", self.label())
        self.assertIn("frame 61 of 61", self.label())
        # And back to the first, at its left end.
        self.browser.click(r["x"] + 1, r["y"] + r["height"] / 2)
        self.assertEqual(self.frame(), 0)

    def test_frames_differ_on_screen(self):
        self.go_home()
        first = self.canvas_shot()
        self.browser.key("End")
        last = self.canvas_shot()
        self.assertNotEqual(first[2], last[2])

    def test_figure_timesteps_are_marked(self):
        marks = self.browser.evaluate(
            "Array.from(document.querySelectorAll('#marks .mark')).map(m => m.textContent)")
        self.assertEqual(marks, ["t195", "t215", "t220", "t225", "t230", "t245", "t255", "t300"])
        r = self.browser.rect("#marks .mark:nth-child(2)")
        self.browser.click(r["x"] + r["width"] / 2, r["y"] + r["height"] / 2)
        self.assertEqual(self.frame(), 43)
        # The mark's tick (its left edge) stands under the slider's thumb:
        # the thumb is the only ink above and below the track's line.
        s = self.browser.rect("#slider")
        _, _, rows = self.browser.screenshot(s)
        thumb = [x for x in range(len(rows[0])) if sum(rows[1][x]) < 600]
        self.assertTrue(thumb)
        centre = s["x"] + (thumb[0] + thumb[-1]) / 2
        self.assertLessEqual(abs(centre - r["x"]), 3, (centre, r["x"]))

    def test_play_advances_and_space_toggles(self):
        self.go_home()
        self.assertFalse(self.playing())
        self.browser.key(" ")
        self.assertTrue(self.playing())
        time.sleep(0.8)  # 10 frames a second
        self.browser.key(" ")
        self.assertFalse(self.playing())
        stopped = self.frame()
        self.assertGreater(stopped, 0)
        time.sleep(0.4)
        self.assertEqual(self.frame(), stopped)
        # The play button does the same; at the end play stops by itself.
        self.browser.key("End")
        r = self.browser.rect("#play")
        self.browser.click(r["x"] + r["width"] / 2, r["y"] + r["height"] / 2)
        self.assertTrue(self.playing())
        self.assertEqual(self.frame(), 0)  # from the end, play starts over
        self.browser.click(r["x"] + r["width"] / 2, r["y"] + r["height"] / 2)
        self.assertFalse(self.playing())
        self.assertEqual(self.browser.errors(), [])


class Figure4Overlay(Page):
    @classmethod
    def setUpClass(cls):
        cls.page = animate(["--overlay", os.path.join(SOURCE, "decks", "fig04.deck")],
                           os.path.join(WORK, "fig04-overlay.html"))
        super().setUpClass()

    def test_two_runs_with_a_legend(self):
        self.assertEqual(self.browser.errors(), [])
        self.assertEqual(
            self.browser.evaluate("JSON.parse(document.getElementById('solwave-data').textContent)"
                                  ".runs.map(r => [r.label, r.stroke])"),
            [["run 1: EPS = 0.02", "solid"], ["run 2: EPS = 0", "dotted"]])
        # The legend: two samples of line in the top margin, drawn in ink,
        # one unbroken (solid), one broken (dotted).
        shot = self.canvas_shot()
        _, _, rows = shot
        x0 = 860 - 24 - 250
        def inked(row, x):  # a line 1.1 px wide, centred on row, antialiased
            return min(sum(rows[y][x]) for y in (row - 1, row, row + 1)) < DARK
        solid = [inked(10, x) for x in range(x0, x0 + 36)]
        dotted = [inked(26, x) for x in range(x0, x0 + 36)]
        self.assertGreater(sum(solid), 30)
        self.assertLess(sum(dotted), 30)
        self.assertGreater(sum(dotted), 3)


def long_deck(path):
    """510 particles, every timestep printed from 0 to 9999: 10,000 frames."""
    cards = [
        "       .01        0.        0.       .02       10.",
        "  510    1    1",
        "      .001       .02    1 9999    1",
        "    1    7  504",
        "  60.  50.  40.  30.  20.  10.",
        "  10.  20.  30.  40.  50.  60.",
    ]
    with open(path, "w") as f:
        f.write("\n".join(cards) + "\n")
    return path


class LongRun(Page):
    @classmethod
    def setUpClass(cls):
        deck = long_deck(os.path.join(WORK, "long510.deck"))
        cls.page = animate(["--fps", "60", deck], os.path.join(WORK, "long510.html"))
        started = time.monotonic()
        super().setUpClass()
        cls.load_seconds = time.monotonic() - started

    def test_plays_without_stutter(self):
        self.assertEqual(self.browser.errors(), [])
        self.assertEqual(self.browser.evaluate("window.solwaveAnimation.count"), 10000)
        size = os.path.getsize(self.page)
        self.go_home()
        self.browser.key(" ")
        timing = self.browser.evaluate("""new Promise(done => {
            const stamps = [], start = Number(document.body.getAttribute('data-frame'));
            function tick(now) {
              stamps.push(now);
              if (now - stamps[0] < 3000) requestAnimationFrame(tick);
              else done({stamps, frames: Number(document.body.getAttribute('data-frame')) - start});
            }
            requestAnimationFrame(tick);
        })""")
        self.browser.key(" ")
        stamps = timing["stamps"]
        gaps = sorted(b - a for a, b in zip(stamps, stamps[1:]))
        seconds = (stamps[-1] - stamps[0]) / 1000
        fps = (len(stamps) - 1) / seconds
        played = timing["frames"] / seconds
        print("\nmeasured: 10,000 frames of 510 particles: page %d bytes, opened in %.2f s; "
              "requestAnimationFrame %.1f per second, median gap %.1f ms, 95th percentile %.1f ms, "
              "longest %.1f ms; %.1f frames of the run shown per second at --fps 60"
              % (size, self.load_seconds, fps, gaps[len(gaps) // 2], gaps[int(len(gaps) * 0.95)],
                 gaps[-1], played))
        self.assertGreater(fps, 30)
        self.assertGreater(played, 30)
        self.assertLess(gaps[int(len(gaps) * 0.95)], 50)

    def test_a_frame_is_drawn_well_within_a_refresh(self):
        # What the page does for one frame, timed apart from the browser's
        # pace: 500 steps by the arrow key, each drawn and read back (which
        # makes the canvas rasterise it there and then).
        self.go_home()
        ms = self.browser.evaluate("""(() => {
            const g = document.getElementById('string').getContext('2d');
            const start = performance.now();
            for (let i = 0; i < 500; ++i) {
              document.dispatchEvent(new KeyboardEvent('keydown', {key: 'ArrowRight'}));
              g.getImageData(0, 0, 1, 1);
            }
            return (performance.now() - start) / 500;
        })()""")
        self.assertEqual(self.frame(), 500)
        print("\nmeasured: one frame of 510 particles is drawn in %.2f ms" % ms)
        # Half of a 60 Hz screen's 16.7 ms.
        self.assertLess(ms, 8.3)


def deck_with(path, dx, kmax=10, iprint=1):
    """Figure 1's string with another DX."""
    cards = [
        "       .01        0.        0.%10s       10." % dx,
        "  101    1    1",
        "      .001       .02    1%5d%5d" % (kmax, iprint),
        "    1    7  101",
        "  60.  50.  40.  30.  20.  10.",
        "",
    ]
    with open(path, "w") as f:
        f.write("\n".join(cards) + "\n")
    return path


class DegenerateRanges(unittest.TestCase):
    """Pages whose ranges are zero, subnormal, huge or NaN, made by the
    command and, to try the page's own guards, with the data's steps set
    to what no command writes: each page must open, draw and answer within
    the load's timeout, never hang the tab."""

    @classmethod
    def setUpClass(cls):
        cls.browser = Chromium(CHROMIUM)
        cls.pages = {}
        for name, dx, extra in [("subnormal", "1.E-45", ["--particles", "1:2"]),
                                ("zero", "0.", []),
                                ("huge", "1.E38", ["--particles", "1:2"]),
                                ("nan", "20.", [])]:
            deck = deck_with(os.path.join(WORK, "range-%s.deck" % name), dx)
            source = deck
            if name == "nan":  # DX printed as asterisks: read back as no number
                source = os.path.join(WORK, "range-nan.out")
                with open(source, "w") as f:
                    subprocess.run([SOLWAVE, "run", deck], stdout=f, check=True)
            cls.pages[name] = animate([*extra, source], os.path.join(WORK, "range-%s.html" % name))
        base = cls.pages["subnormal"]  # xMin 1e-45: a step of 0 counts from Infinity
        with open(base) as f:
            page = f.read()
        for name, steps in [("step-0", '"xStep":0,"yLow":0,"yHigh":0,"yStep":0'),
                            ("step-tiny", '"xStep":1e-300,"yLow":-1e300,"yHigh":1e300,"yStep":1e-300'),
                            ("step-null", '"xStep":null,"yLow":null,"yHigh":null,"yStep":null')]:
            changed = re.sub(r'"xStep":[^,]*,"yLow":[^,]*,"yHigh":[^,]*,"yStep":[^}]*', steps, page)
            assert changed != page
            path = os.path.join(WORK, "range-%s.html" % name)
            with open(path, "w") as f:
                f.write(changed)
            cls.pages[name] = path

    @classmethod
    def tearDownClass(cls):
        cls.browser.close()

    def test_every_page_opens_and_steps(self):
        for name, path in sorted(self.pages.items()):
            with self.subTest(page=name):
                started = time.monotonic()
                self.browser.load(path, timeout=20)
                self.assertEqual(self.browser.evaluate("window.solwaveAnimation.count", timeout=20),
                                 11)
                self.browser.key("End")
                self.assertEqual(
                    self.browser.evaluate("document.body.getAttribute('data-frame')", timeout=20),
                    "10")
                self.assertEqual(self.browser.errors(), [])
                print("\nmeasured: the %s page opened and stepped in %.2f s"
                      % (name, time.monotonic() - started))

    def test_the_command_writes_no_zero_step(self):
        for name in ("subnormal", "zero", "huge", "nan"):
            with open(self.pages[name]) as f:
                scale = re.search(r'"scale":\{[^}]*\}', f.read()).group(0)
            with self.subTest(page=name, scale=scale):
                self.assertNotIn('Step":0,', scale)
                self.assertNotIn('Step":0}', scale)
                self.assertNotIn("null", scale)


if __name__ == "__main__":
    if not CHROMIUM or not os.access(CHROMIUM, os.X_OK):
        print("SKIP: chromium is not installed, so the animation cannot be tried in a browser "
              "(apt-get install chromium)")
        sys.exit(77)
    unittest.main(verbosity=2)
