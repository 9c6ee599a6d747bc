#!/bin/sh
# report_render.sh — the HTML report as a browser shows it: `gmss demo`
# writes the sample problem and its report, a second run of the same job
# with a short global tuning (and a title full of markup) writes a report
# with the tuning curve; headless Chromium (Debian's chromium) renders
# both, and the DOM it built and its screenshot are checked:
#
#   contents (links to every section), the warnings, the effective job,
#   the root classification table (108 rows), the effective-mass table
#   (T1..R3), the SRS plot of the governing modes with Q stated and the
#   interface SRS, a Q_sl heat map per case (60 x 91 cells, Hz axes, a
#   value on each cell's hover, clipped colours), the largest-bound table
#   with the dominant (s, l) pair of every case, a tuning curve per case
#   with the design alpha marked and the edge warning, ratios < 1 in red
#   and counted at the top, the provenance (SHA-256 against hashlib), the
#   CSV tables beside the report, units (SI headers; "model units" in the
#   HDF5 when not stated), the escaped title (shown
#   as text, no script element); the largest member-load / displacement /
#   acceleration bounds with the (s, l) pair behind each (the top bound of
#   each equal to the largest in the HDF5 output, read with h5py); the screenshot is not blank (non-white
#   pixels and the heat map's many colours, counted with PIL when present,
#   else by decoding the PNG with zlib).
#
#   tests/report_render.sh [BUILD_DIR [OUT_DIR]]
#
# The gmss executable is $GMSS_EXE (meson test sets it), else
# BUILD_DIR/gmss (default build/gmss).  OUT_DIR (default: a temporary
# directory, removed at the end) keeps the reports, DOM dumps and the
# screenshot.  Prints TAP.  Skips (TAP "1..0 # SKIP", exit 0: meson's TAP
# protocol reads a nonzero exit as an error) when chromium is absent or
# when run under valgrind (memcheck over a shell and a browser checks
# nothing of gmss; the plain and sanitizer passes run it).  The page
# fetches nothing; Chromium runs with its background networking off.
set -u

case "${LD_PRELOAD:-}" in
*vgpreload*)
    echo "1..0 # SKIP under valgrind (the render test runs in the plain and ASan passes)"
    exit 0
    ;;
esac
build=${1:-build}
exe=${GMSS_EXE:-$build/gmss}
chromium=${CHROMIUM:-/usr/bin/chromium}
py=/usr/bin/python3
[ -x "$py" ] || py=python3
if [ ! -x "$chromium" ]; then
    echo "1..0 # SKIP $chromium not installed (apt-get install chromium)"
    exit 0
fi
if [ ! -x "$exe" ]; then
    echo "1..0 # SKIP $exe not built"
    exit 0
fi
keep=1
if [ $# -ge 2 ]; then
    out=$2
    mkdir -p "$out"
else
    out=$(mktemp -d /tmp/gmss_report_render.XXXXXX)
    keep=0
fi
profile=$(mktemp -d /tmp/gmss_chromium_profile.XXXXXX)
cleanup() {
    rm -rf "$profile"
    [ "$keep" = 1 ] || rm -rf "$out"
}
trap cleanup EXIT

n=0
fail=0
ok() {
    n=$((n + 1))
    if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fail=1; fi
}
t0=$(date +%s)

"$exe" demo "$out/demo" >"$out/demo.log" 2>&1
ok $? "gmss demo wrote the sample and its report"
report="$out/demo/gmss_sample.html"
[ -s "$report" ]; ok $? "demo report $report"
# issue 16: the demo's sample.ini runs the recommended analysis (one case,
# nothing below 1); the checks below pin the seed job's 4 cases and its
# ratios below 1: its verify run rewrites the same report
"$exe" verify "$out/demo/sample_seed.ini" >>"$out/demo.log" 2>&1
ok $? "gmss verify of the seed job (samples/sample_seed.ini) rewrote the report"

# the same job with a 3-step global tuning, the report only, and a title
# that must be shown as text
tuned="$out/demo/tuned.ini"
sed -e 's/^tuning = none$/tuning = global\nalpha_min = 0.99\nalpha_max = 1.01\nalpha_step = 0.01/' \
    -e 's/^title = .*/title = Tuned <script>alert(1)<\/script> \& co\nunits = SI/' \
    -e 's/^basename = .*/basename = tuned/' \
    -e 's/^op2 = yes$/op2 = no/' -e 's/^hdf5 = yes$/hdf5 = no/' \
    -e 's/^punch = yes$/punch = no/' "$out/demo/sample_seed.ini" >"$tuned"
"$exe" run "$tuned" >"$out/tuned.log" 2>&1
ok $? "gmss run of the job with tuning = global (3 factors)"
[ -s "$out/demo/tuned.html" ]; ok $? "tuned report written"
t1=$(date +%s)

flags="--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
 --disable-background-networking --disable-component-update --disable-sync
 --user-data-dir=$profile"
# one launch gives the DOM (stdout) and the screenshot; 9000 px holds the
# whole demo report at 1200 px wide
# shellcheck disable=SC2086
timeout 180 "$chromium" $flags --screenshot="$out/demo.png" \
    --window-size=1200,9000 --dump-dom "file://$report" \
    >"$out/demo.dom.html" 2>"$out/chromium.log"
[ -s "$out/demo.dom.html" ]; ok $? "chromium rendered the demo report (DOM dumped)"
[ -s "$out/demo.png" ]; ok $? "screenshot $out/demo.png"
# shellcheck disable=SC2086
timeout 180 "$chromium" $flags --dump-dom "file://$out/demo/tuned.html" \
    >"$out/tuned.dom.html" 2>>"$out/chromium.log"
[ -s "$out/tuned.dom.html" ]; ok $? "chromium rendered the tuned report"
t2=$(date +%s)

# what the browser built: sections, tables, plots; the screenshot's pixels
"$py" - "$n" "$out/demo.dom.html" "$out/tuned.dom.html" "$out/demo.png" "$out/demo/gmss_sample.h5" "$out/demo" <<'PY'
import csv, hashlib, os, re, struct, sys, zlib
from html.parser import HTMLParser

n = int(sys.argv[1])
fail = 0

def ok(cond, what):
    global n, fail
    n += 1
    print(("ok" if cond else "not ok") + " %d - %s" % (n, what))
    if not cond:
        fail = 1

def skip(what, why):
    global n
    n += 1
    print("ok %d - %s # SKIP %s" % (n, what, why))

class Dom(HTMLParser):
    """Sections (by h2), tables (caption, header, rows of cell text), SVGs
    (element counts, polyline point counts, fill colours), the title."""
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack = []
        self.h2 = []            # h2 texts in order
        self.section = None     # current h2 text
        self.tables = []
        self.svgs = []
        self.title = None
        self.scripts = 0
        self.links = []
        self.warn = []
        self._text = None
        self._cell = None
        self._tab = None
        self._svg = None
        self._warn = None
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self.stack.append(tag)
        if tag == "script":
            self.scripts += 1
        if tag in ("h2", "title", "caption", "text"):
            self._text = ""
        if tag == "a" and "href" in a:
            self.links.append(a["href"])
        if tag == "div" and a.get("class") == "warn":
            self._warn = ""
        if tag == "table":
            self._tab = {"section": self.section, "caption": "", "head": [],
                         "rows": []}
            self.tables.append(self._tab)
        if tag == "tr" and self._tab is not None:
            self._row = []
        if tag in ("td", "th"):
            self._cell = ""
        if tag == "svg":
            self._svg = {"section": self.section, "count": {}, "points": [],
                         "fills": set(), "texts": []}
            self.svgs.append(self._svg)
        if self._svg is not None:
            self._svg["count"][tag] = self._svg["count"].get(tag, 0) + 1
            if tag == "polyline":
                self._svg["points"].append(len(a.get("points", "").split()))
            if tag == "path":
                self._svg["points"].append(len(re.findall(r"[-\d.]+[ ,][-\d.]+", a.get("d", ""))))
            if tag == "rect" and "fill" in a:
                self._svg["fills"].add(a["fill"])
    def handle_endtag(self, tag):
        while self.stack and self.stack.pop() != tag:
            pass
        if tag == "h2":
            self.h2.append(self._text.strip())
            self.section = self._text.strip()
        if tag == "title" and self._svg is None:
            self.title = self._text
        if tag == "caption" and self._tab is not None:
            self._tab["caption"] = self._text.strip()
        if tag == "text" and self._svg is not None:
            self._svg["texts"].append(self._text)
        if tag in ("td", "th") and self._cell is not None:
            self._row.append((tag, self._cell.strip()))
            self._cell = None
        if tag == "tr" and self._tab is not None:
            if all(t == "th" for t, _ in self._row):
                self._tab["head"] = [c for _, c in self._row]
            else:
                self._tab["rows"].append([c for _, c in self._row])
        if tag == "table":
            self._tab = None
        if tag == "svg":
            self._svg = None
        if tag == "div" and self._warn is not None:
            self.warn.append(self._warn.strip())
            self._warn = None
    def handle_data(self, d):
        if self._text is not None:
            self._text += d
        if self._cell is not None:
            self._cell += d
        if self._warn is not None:
            self._warn += d

def parse(path):
    d = Dom()
    with open(path, encoding="utf-8") as f:
        d.feed(f.read())
    return d

def table(d, pred):
    for t in d.tables:
        if pred(t):
            return t
    return None

d = parse(sys.argv[2])
# contents: a link to every numbered section, each section present
secs = [h for h in d.h2 if h not in ("Contents",) and not re.match(r"\d+ warnings?$", h)]
ok("Contents" in d.h2 and all("#s%d" % i in d.links for i in range(1, 6)),
   "contents: links #s1..#s5 (%d links)" % len(d.links))
for want in ("Inputs and options", "Appendix C recovery",
             "New spacecraft: mass and effective mass",
             "Shock spectra of the recovered modal accelerations and v0",
             "Pair bounds and the bounds per case"):
    ok(want in secs, "section '%s' shown" % want)
# warnings: the count heading and the warning text on the page
nw = [h for h in d.h2 if re.match(r"\d+ warnings?$", h)]
ok(nw and d.warn and "samples per cycle" in d.warn[0],
   "warnings: '%s', first: %s" % (nw[0] if nw else "-", d.warn[0][:70] if d.warn else "-"))
# the effective job
t = table(d, lambda t: t["head"][:1] == ["effective job file (defaults marked)"])
rows = [r[0] for r in t["rows"]] if t else []
ok(t is not None and "interface_grid = 116" in rows and
   any(r.endswith("; (default)") for r in rows) and "[bounds]" in rows,
   "effective job table: %d lines, interface_grid = 116, defaults marked" % len(rows))
# root classification: every root, the classes
t = table(d, lambda t: t["caption"] == "Root classification")
rows = t["rows"] if t else []
cls = {r[3] for r in rows if len(r) > 3}
ok(t is not None and t["head"][:4] == ["root", "frequency Hz", "g", "class"] and
   len(rows) == 108 and {"LV", "null-mass", "complex"} <= cls and
   sum(r[3] == "LV" for r in rows) == 96,
   "root classification: %d rows (108), classes %s, 96 LV" % (len(rows), sorted(cls)))
# effective mass table
t = table(d, lambda t: t["caption"].startswith("Rigid mass about the interface"))
rows = t["rows"] if t else []
ok(t is not None and [r[0] for r in rows] == ["T1", "T2", "T3", "R1", "R2", "R3"] and
   all(re.match(r"^-?[\d.]+(e[-+]?\d+)?$", r[2]) for r in rows),
   "effective-mass table: T1..R3 with percentages (%s)" %
   ", ".join(r[2] for r in rows))
# the SRS plot: the governing LV modes (share of the largest Q_s^2 in the
# legend), Q stated, a floor 4 decades below the top; the interface SRS
srs = [s for s in d.svgs if s["section"] == "Shock spectra of the recovered modal accelerations and v0"]
series = srs[0]["points"] if srs else []
ok(srs and len(series) >= 6 and sum(series) >= 6 * 50 and
   any("v0" in x for x in srs[0]["texts"]) and
   any("(Q = 50)" in x for x in srs[0]["texts"]) and
   any(re.match(r"LV \d+, [\d.]+ Hz, \d+ %$", x) for x in srs[0]["texts"]) and
   "share of a largest Q_s^2" in open(sys.argv[2], encoding="utf-8").read(),
   "SRS plot: governing modes named with their share, Q = 50 stated, "
   "%d drawn pieces (points %s), legend names v0" % (len(series), series[:6]))
def log_ticks(svg):
    v = []
    for x in svg["texts"]:
        try:
            v.append(float(x))
        except ValueError:
            pass
    return v
tk = [t for t in log_ticks(srs[0]) if t > 0] if srs else []
ok(tk and max(tk) / min(tk) <= 1e7,
   "SRS plot axes on a sane range: ticks %.3g .. %.3g" % (min(tk) if tk else 0, max(tk) if tk else 0))
isrs = [s for s in d.svgs if any("interface acceleration" in x for x in s["texts"])]
ok(isrs and len(isrs[0]["points"]) >= 1 and max(isrs[0]["points"]) >= 50 and
   any(x == "T1" for x in isrs[0]["texts"]),
   "interface acceleration SRS plotted (%s)" % (isrs[0]["points"] if isrs else "-"))
# the Q_sl heat maps: S x (LV terms) cells in many colours; the 6 rigid-body
# modes are one term (issue 15): 90 elastic LV modes + the rigid body
hm = [s for s in d.svgs if any(x.startswith("Q_sl") for x in s["texts"])]
nrect = hm[0]["count"].get("rect", 0) if hm else 0
ok(hm and nrect >= 60 * 91 and len(hm[0]["fills"]) >= 50,
   "Q_sl heat map: %d cells (>= 60 x 91 LV terms), %d colours" %
   (nrect, len(hm[0]["fills"]) if hm else 0))
# the largest bounds with their dominant pairs
t = table(d, lambda t: t["caption"] == "Largest modal bound per case")
rows = t["rows"] if t else []
ok(t is not None and len(rows) == 4 and
   all(re.match(r"(LV mode \d+(\+\d+)* \([\d.]+ Hz(, degenerate)?\)|rigid body), \d+ %",
                r[-1]) for r in rows) and
   all(float(r[5]) > 0 for r in rows),
   "largest modal bound per case: %d cases, each with its dominant pair (%s)" %
   (len(rows), rows[0][-1] if rows else "-"))
# the largest member-load / displacement / acceleration bounds with the
# pairs behind them: every row names a spacecraft mode and an LV mode with
# their shares, and the first row's bound is the largest value of that
# quantity in the HDF5 output, read here by h5py (an independent reader)
def h5_max(path, group, names):
    try:
        import h5py
    except ImportError:
        return None
    with h5py.File(path, "r") as f:
        best = 0.0
        g = f[group]
        dsets = [g] if isinstance(g, h5py.Dataset) else [g[k] for k in g]
        for ds in dsets:
            a = ds[()]
            for nm in a.dtype.names:
                if nm in names or (names == "*" and nm not in ("EID", "ID", "DOMAIN_ID")):
                    col = a[nm].astype(float).ravel()
                    if col.size:
                        best = max(best, float(abs(col).max()))
        return best
# an LV term: a mode, a degenerate cluster "7+8 (f Hz, degenerate)" or the
# rigid-body subspace (issue 15)
pair_re = re.compile(r"^(\d+(\+\d+)* \([\d.e+-]+ Hz(, degenerate)?\)|rigid body), \d+ %$")
for what, cap, grp, names in (
        ("member-load", "Largest member-load bounds", "/NASTRAN/RESULT/ELEMENTAL/ELEMENT_FORCE", "*"),
        ("displacement", "Largest displacement bounds", "/NASTRAN/RESULT/NODAL/DISPLACEMENT", ("X", "Y", "Z", "RX", "RY", "RZ")),
        ("acceleration", "Largest acceleration bounds", "/NASTRAN/RESULT/NODAL/ACCELERATION", ("X", "Y", "Z", "RX", "RY", "RZ"))):
    t = table(d, lambda t: t["caption"].startswith(cap))
    rows = t["rows"] if t else []
    ok(t is not None and len(rows) == 10 and
       t["head"][:2] == ["case", "quantity"] and t["head"][2].startswith("bound (model units") and
       t["head"][3:] == ["spacecraft mode s (share)", "LV mode l of that s (share)"] and
       all(pair_re.match(r[3]) and pair_re.match(r[4]) for r in rows) and
       all(float(rows[k][2]) >= float(rows[k + 1][2]) for k in range(len(rows) - 1)),
       "largest %s bounds: %d rows, descending, each with its (s, l) pair and shares (%s | %s | %s)" %
       (what, len(rows), rows[0][1] if rows else "-", rows[0][3] if rows else "-", rows[0][4] if rows else "-"))
    hm5 = h5_max(sys.argv[5], grp, names)
    if hm5 is None:
        skip("largest %s bound = the HDF5 output's largest" % what, "python3-h5py not installed")
    else:
        top = float(rows[0][2]) if rows else float("nan")
        ok(abs(top - hm5) <= 1e-4 * hm5,
           "largest %s bound %.6g = largest in the HDF5 output by h5py %.6g" % (what, top, hm5))
ok(d.scripts == 0, "no script element in the demo report")

raw = open(sys.argv[2], encoding="utf-8").read()
outdir = sys.argv[6]
# Q_sl heat maps: one per case (or a line naming the case it equals), axes
# in Hz, colours clipped 3 decades below the top, a value on every cell
hms = [s for s in d.svgs if any(x.startswith("Q_sl, case ") for x in s["texts"])]
same = len(re.findall(r"<p>Q_sl of case \d+: [^<]*the same as case \d+", raw))
ok(len(hms) >= 1 and len(hms) + same == 4 and
   all(any(x == "spacecraft mode s (Hz)" for x in h["texts"]) and
       any(x.endswith(" Hz") for x in h["texts"]) for h in hms),
   "Q_sl heat maps: %d drawn + %d equal to an earlier case = the 4 cases, axes in Hz" % (len(hms), same))
m = re.search(r'(<svg[^>]*>(?:(?!</svg>).)*?Q_sl, case 1(?:(?!</svg>).)*</svg>)\s*<figcaption>([^<]*)', raw, re.S)
# columns are the bound's LV terms (issue 15): 90 elastic modes "LV l (f Hz)"
# and the rigid-body subspace "rigid body"
ntitle = len(re.findall(r"<title>[^<]*Hz, (?:LV [^<]*Hz\)|rigid body): [-\d.e+]+</title>", m.group(1))) if m else 0
ok(m and ntitle == 60 * 91 and "decades below the largest value" in m.group(2),
   "case 1 heat map: %d cells with 'f Hz, LV term: value' on hover (60 x 91), colour range clipped: %s" %
   (ntitle, m.group(2)[:90] if m else "-"))
# not a bound: every ratio < 1 red, counted at the top
cons = re.search(r"<caption>bound / exact peak per case and quantity</caption>(.*?)</table>", raw, re.S)
rows_html = re.findall(r"<tr>(.*?)</tr>", cons.group(1), re.S) if cons else []
csvp = os.path.join(outdir, "gmss_sample_conservatism.csv")
crow = list(csv.reader(open(csvp))) if os.path.exists(csvp) else []
red_min = sum(1 for r in rows_html if re.search(r'<td class="num bad">[^<]*</td><td class="num">[^<]*</td><td class="num">[^<]*</td><td>', r))
want_min = sum(1 for r in crow[1:] if float(r[5]) < 1)
red_all = len(re.findall(r'class="num bad">([-\d.e+]+)<', raw))
below = sum(int(r[4]) for r in crow[1:])
ok(cons and crow and red_min == want_min and want_min > 0 and
   all(float(v) < 1 or True for v in []) and
   any(("%d of " % below) in w and "NOT bounds" in w for w in d.warn),
   "ratios < 1 in red: %d summary rows with min < 1 red (%d in the CSV), %d red cells in all, "
   "the warning at the top counts %d items" % (red_min, want_min, red_all, below))
bad_vals = [float(v) for v in re.findall(r'<td class="num bad">([-\d.e+]+)</td></tr>', raw)]
ok(bad_vals and all(v < 1 for v in bad_vals),
   "every red ratio of the worst-item tables is below 1 (%d, max %.4g)" %
   (len(bad_vals), max(bad_vals) if bad_vals else 0))
# provenance: version, date, host; every input's size and SHA-256 (hashlib)
t = table(d, lambda t: t["caption"] == "Inputs of the run")
rows = t["rows"] if t else []
good = 0
for r in rows:
    if os.path.exists(r[1]) and int(r[2]) == os.path.getsize(r[1]) and \
       r[3] == hashlib.sha256(open(r[1], "rb").read()).hexdigest():
        good += 1
ok(t and len(rows) >= 8 and good == len(rows) and rows[0][0] == "job file" and
   re.search(r"Written by gmss \d+\.\d+\.\d+ on \d{4}-\d\d-\d\d \d\d:\d\d:\d\d UTC, host \S+", raw) and
   "Units: model units, not stated" in raw,
   "provenance: %d inputs, size and SHA-256 equal to hashlib's for %d; version, date, host, units stated" % (len(rows), good))
# the bound tables as CSV beside the report, linked, the same rows
links = [l for l in d.links if l.endswith(".csv")]
t = table(d, lambda t: t["caption"] == "Largest modal bound per case")
lp = os.path.join(outdir, "gmss_sample_largest_modal_bounds.csv")
lc = list(csv.reader(open(lp))) if os.path.exists(lp) else []
ok(len(links) >= 5 and all(os.path.exists(os.path.join(outdir, l)) for l in links) and
   t and lc and lc[0] == t["head"] and lc[1:] == t["rows"],
   "bound tables as CSV: %d linked files beside the report; the largest-bound CSV has the table's %d rows" %
   (len(links), len(lc) - 1))
# units: not stated -> "model units" in the HDF5, never "m/s"
try:
    import h5py
    with h5py.File(sys.argv[5], "r") as f:
        u = [f[k].attrs.get("units", b"").decode() for k in ("/GMSS/V0/V0", "/GMSS/V0/A_PEAK")]
    ok(u == ["model units", "model units"], "HDF5 /GMSS/V0 units without [job] units: %s" % u)
except ImportError:
    skip("HDF5 /GMSS/V0 units", "python3-h5py not installed")

d2 = parse(sys.argv[3])
tc = [s for s in d2.svgs if any(x.startswith("Global tuning curve, case ") for x in s["texts"])]
ok(len(tc) == 4 and all(c["points"] and c["points"][0] == 3 for c in tc) and
   all(any(x.startswith("design alpha ") for x in c["texts"]) for c in tc),
   "tuning curves: one per case (%d), Qbar(alpha) over 3 factors, the design alpha marked" % len(tc))
ok(any("on the edge of the tuning range [0.99, 1.01]" in w for w in d2.warn),
   "a design alpha on the edge of the range is warned about (%d warnings)" % len(d2.warn))
t = table(d2, lambda t: t["caption"].startswith("Largest member-load bounds"))
ok(t and t["head"][2] == "bound (N; N m for moments)" and
   "Units: SI" in open(sys.argv[3], encoding="utf-8").read(),
   "units = SI: member-load bounds headed %r" % (t["head"][2] if t else "-"))
ok(d2.title == "Tuned <script>alert(1)</script> & co",
   "the title with markup is shown as text: %r" % d2.title)
ok(d2.scripts == 0, "no script element in the tuned report")
t = table(d2, lambda t: t["caption"] == "Largest modal bound per case")
ok(t is not None and all(r[3].startswith("global ") for r in t["rows"]),
   "tuned cases report their design alpha (%s)" % (t["rows"][0][3] if t else "-"))

# the screenshot: not blank, and the heat map's colours are on it
def png_stats(path):
    """(size, pixels with a channel below 235, distinct colours, how)"""
    try:
        from PIL import Image
        from PIL import ImageChops
        im = Image.open(path).convert("RGB")
        # 1 where a channel is below 235; a pixel counts when any is
        r, g, b = im.point(lambda v: 1 if v < 235 else 0).split()
        anych = ImageChops.lighter(ImageChops.lighter(r, g), b)
        nonwhite = anych.histogram()[1]
        colours = len(im.getcolors(1 << 24))
        return im.size, nonwhite, colours, "PIL"
    except ImportError:
        pass
    size, px = png_rgb_zlib(path)
    return size, sum(1 for p in px if min(p) < 235), len(set(px)), "zlib"

def png_rgb_zlib(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        ln, typ = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + ln]
        if typ == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype in (2, 6)
            bpp = 3 if ctype == 2 else 4
        elif typ == b"IDAT":
            idat += body
        pos += 12 + ln
    raw = zlib.decompress(idat)
    stride = w * bpp
    prev = bytearray(stride)
    px = []
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        px.extend(tuple(line[i:i + 3]) for i in range(0, stride, bpp))
        prev = line
    return (w, h), px

(w, h), nonwhite, colours, how = png_stats(sys.argv[4])
ok(w == 1200 and h == 9000, "screenshot is 1200 x 9000 (%d x %d)" % (w, h))
ok(nonwhite > 0.03 * w * h,
   "screenshot is not blank: %.1f %% non-white pixels (%s)" % (100.0 * nonwhite / (w * h), how))
ok(colours >= 200,
   "screenshot shows the plots and the heat map: %d distinct colours" % colours)
print("1..%d" % n)
sys.exit(fail)
PY
rc=$?
t3=$(date +%s)
echo "# times: gmss demo + tuned run $((t1 - t0)) s, chromium $((t2 - t1)) s, checks $((t3 - t2)) s"
if [ $rc -ne 0 ] || [ $fail -ne 0 ]; then
    echo "# outputs: $out (kept: give OUT_DIR to keep them on success)"
    keep=1
    exit 1
fi
exit 0
