#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/ci_reports.sh BINARY SOURCE_DIR CASE: the reports CI systems and people read, through the real binary.
#   junit  valid against the strict Ant schema (tests/cli/junit-ant.xsd, with xmllint), with timestamp, hostname,
#          and each testcase's file and line; a testcase that holds its output is refused by the schema
#   json   every report these runs write is valid against docs/report.schema.json (python3-jsonschema), each
#          result with the same keys; `list --format json` is one document too
#   html   one self-contained page: a table row per identity with its verdict, an <svg> per refuted identity and two
#          per conditional one, nothing fetched from the network; rendered by chromium where it is installed
# Exits 77 (skipped) when the checker the case needs is not installed.
set -u
bin=$(realpath "$1") src=$(realpath "$2") case=$3
failures=0
fail() {
  echo "FAILED: $*"
  failures=$((failures + 1))
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
export MATHC_PROGRESS=none

# One identity of each verdict, at known lines: proved (3), refuted (4), conditional (5), error (6).
printf 'suite t\nvars U V : quat\nholds fine: U*x0 == U*x0\nfails comm: U^V == V^U\nfails cond: U*V == (x0*V)^(U*x0) + [0 0 0 2*U(3)*V(0)]\nholds shape: U*[1 2 3] == U\n' >t.mcv
printf 'suite bad\nholds a U == U\n' >bad.mcv

case $case in
junit)
  command -v xmllint >/dev/null || exit 77
  schema=$src/tests/cli/junit-ant.xsd
  "$bin" run t.mcv bad.mcv --format junit >all.xml 2>/dev/null
  "$bin" run t.mcv --write-baseline base.json >/dev/null 2>&1
  "$bin" run t.mcv --baseline base.json --format junit >baseline.xml 2>/dev/null
  "$bin" prove 'U^V == V^U' --vars 'U V : quat' --format junit >prove.xml 2>/dev/null
  for report in all.xml baseline.xml prove.xml; do
    xmllint --noout --schema "$schema" "$report" 2>errors.txt || fail "$report is not valid: $(cat errors.txt)"
  done
  grep -q '<testcase classname="t" name="comm" time="[0-9.]*" file="t.mcv" line="4">' all.xml ||
    fail "the refuted testcase has no file and line: $(grep comm all.xml)"
  grep -q 'name="shape" time="[0-9.]*" file="t.mcv" line="6"' all.xml || fail "the error testcase's line"
  grep -q 'classname="bad.mcv" name="parse" time="0.000" file="bad.mcv" line="2"' all.xml ||
    fail "the file that did not parse has no line: $(grep parse all.xml)"
  grep -Eq '<testsuite name="t" package="t" id="0" .* timestamp="[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}" hostname="[^"]+">' all.xml ||
    fail "the testsuite has no timestamp or hostname: $(grep '<testsuite ' all.xml)"
  grep -q '<system-out>t.fine: proved' all.xml || fail "the passing identity's evidence is not in the suite's output"
  # The schema is strict: output inside a testcase, or a testsuite without its timestamp, is refused.
  sed 's|</error>|</error><system-out>x</system-out>|' all.xml >inside.xml
  xmllint --noout --schema "$schema" inside.xml 2>/dev/null && fail "the schema accepts output inside a testcase"
  sed 's| timestamp="[^"]*"||' all.xml >stampless.xml
  xmllint --noout --schema "$schema" stampless.xml 2>/dev/null && fail "the schema accepts a testsuite without timestamp"
  ;;
json)
  python3 -c 'import jsonschema' 2>/dev/null || exit 77
  "$bin" run t.mcv bad.mcv --format json >all.json 2>/dev/null
  "$bin" run t.mcv --write-baseline base.json >/dev/null 2>&1
  "$bin" run t.mcv --baseline base.json --format json >baseline.json 2>/dev/null
  "$bin" run t.mcv --filter t.comm --replay "$(python3 -c 'import json,sys; print([r for r in json.load(open("all.json"))["results"] if r["name"] == "comm"][0]["replay"])')" --format json >replay.json 2>/dev/null
  "$bin" prove 'U^V == V^U' --vars 'U V : quat' --format json >prove.json 2>/dev/null
  "$bin" run "$src/docs/examples/given.mcv" --format json >given.json 2>/dev/null
  "$bin" list t.mcv --format json >list.json
  python3 - "$src/docs/report.schema.json" all.json baseline.json replay.json prove.json given.json <<'EOF' || fail "a report is not valid"
import json, sys
import jsonschema
schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
bad = 0
for path in sys.argv[2:]:
    report = json.load(open(path))
    for e in validator.iter_errors(report):
        print(f"{path}: {'/'.join(map(str, e.absolute_path))}: {e.message}")
        bad += 1
    keys = {tuple(r) for r in report["results"]}
    if len(keys) != 1:
        print(f"{path}: the results have different keys: {keys}")
        bad += 1
    if (report["format"], report["version"]) != ("mathc-verify report", 1):
        print(f"{path}: format and version: {report['format']} {report['version']}")
        bad += 1
all_results = {r["name"]: r for r in json.load(open("all.json"))["results"]}
if (all_results["comm"]["file"], all_results["comm"]["line"]) != ("t.mcv", 4):
    print("the refuted identity's file and line:", all_results["comm"]["file"], all_results["comm"]["line"])
    bad += 1
if json.load(open("baseline.json"))["baseline"] is None or json.load(open("all.json"))["baseline"] is not None:
    print("baseline is not an object with --baseline and null without")
    bad += 1
sys.exit(1 if bad else 0)
EOF
  # A report with a key missing from one result is refused: the schema has every key required.
  python3 - "$src/docs/report.schema.json" all.json <<'EOF' || fail "the schema accepts a result without its limit"
import json, sys
import jsonschema
report = json.load(open(sys.argv[2]))
del report["results"][0]["limit"]
sys.exit(0 if list(jsonschema.Draft202012Validator(json.load(open(sys.argv[1]))).iter_errors(report)) else 1)
EOF
  python3 -c 'import json, sys; d = json.load(open("list.json")); sys.exit(0 if (d["format"], d["version"], len(d["identities"])) == ("mathc-verify list", 1, 4) else 1)' ||
    fail "list --format json is not one document of 4 identities: $(cat list.json)"
  ;;
html)
  "$bin" run t.mcv --format html >report.html 2>/dev/null
  [ $? = 1 ] || fail "the exit status is not the run's"
  "$bin" run t.mcv --format json >report.json 2>/dev/null
  python3 - report.html report.json <<'EOF' || fail "the page's structure"
import html.parser, json, re, sys
import xml.etree.ElementTree as ET
page = open(sys.argv[1], encoding="utf-8").read()
results = json.load(open(sys.argv[2]))["results"]
bad = []

class Checker(html.parser.HTMLParser):  # what a browser's tokenizer sees
    def __init__(self):
        super().__init__()
        self.tags = []
        self.remote = []
    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        for name, value in attrs:
            if name in ("src", "href", "xlink:href", "srcset", "action") and value and re.match(r"\s*(https?:)?//", value):
                self.remote.append((tag, name, value))
checker = Checker()
checker.feed(page)
if checker.remote:
    bad.append(f"refers to the network: {checker.remote}")
for tag in ("script", "link", "img", "iframe", "object", "embed"):
    if tag in checker.tags:
        bad.append(f"has a <{tag}>")
if re.search(r"url\(|@import|@font-face", page):
    bad.append("the style fetches something")
if re.findall(r'https?://[^"]*', page) != ["http://www.w3.org/1999/xhtml"] + ["http://www.w3.org/2000/svg"] * page.count("<svg"):
    bad.append("an address other than the namespaces: " + " ".join(re.findall(r'https?://[^"]*', page)))

root = ET.fromstring(page.split("\n", 1)[1])  # after <!DOCTYPE html>: well-formed XML
ns = {"h": "http://www.w3.org/1999/xhtml", "s": "http://www.w3.org/2000/svg"}
rows = root.findall(".//h:table[@class='verdicts']/h:tbody/h:tr", ns)
if len(rows) != len(results):
    bad.append(f"{len(rows)} rows for {len(results)} identities")
for row, r in zip(rows, results):
    cells = row.findall("h:td", ns)
    name = "".join(cells[0].itertext())
    if name != f"{r['suite']}.{r['name']}":
        bad.append(f"row {name} for {r['suite']}.{r['name']}")
    if "".join(cells[2].itertext()) != r["verdict"]:
        bad.append(f"{name}: verdict {''.join(cells[2].itertext())}, the JSON report says {r['verdict']}")
    if "".join(cells[3].itertext()) != ("ok" if r["ok"] else "unexpected"):
        bad.append(f"{name}: result {''.join(cells[3].itertext())}")
    if "".join(cells[4].itertext()).replace(" = ", "==") .replace(" ", "") != r["statement"].replace(" ", ""):
        bad.append(f"{name}: statement {''.join(cells[4].itertext())!r} for {r['statement']!r}")
verdicts = {r["name"]: r["verdict"] for r in results}
if sorted(verdicts.values()) != ["conditional", "error", "proved", "refuted"]:
    bad.append(f"the suite's verdicts changed: {verdicts}")
for r in results:
    if r["verdict"] not in ("refuted", "conditional"):
        continue
    section = [s for s in root.iter("{%s}section" % ns["h"]) if "".join(s.find("h:h2", ns).itertext()).startswith(f"t.{r['name']} ")]
    if len(section) != 1:
        bad.append(f"{r['name']}: {len(section)} sections")
        continue
    plots = section[0].findall(".//s:svg", ns)
    wanted = 2 if r["verdict"] == "conditional" else 1
    if len(plots) != wanted:
        bad.append(f"{r['name']}: {len(plots)} plots, not {wanted}")
    if not section[0].findall(".//s:polyline", ns):
        bad.append(f"{r['name']}: the residual plot has no line")
    if r["verdict"] == "conditional":
        cells = section[0].findall(".//s:svg[@class='plot slice']/s:rect[@width='8']", ns)
        fills = {c.get("fill") for c in cells}
        if len(cells) != 1600 or "#1a9850" not in fills or len(fills) < 3:
            bad.append(f"{r['name']}: the slice has {len(cells)} cells, colours {sorted(fills)[:5]}")
for b in bad:
    print(b)
sys.exit(1 if bad else 0)
EOF
  # A statement is escaped, never markup: a name in a suite cannot inject an element.
  printf 'suite x\nvars U : quat\nholds j: 1 <-> [0 0 0] == x0\n' >x.mcv
  "$bin" run x.mcv --format html 2>/dev/null | grep -q '<span class="num">1</span> <span class="op">&lt;-&gt;</span> \[' ||
    fail "an operator is not escaped"
  if [ -x /usr/bin/chromium ]; then
    profile=$(mktemp -d)
    timeout 120 /usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-background-networking --no-first-run \
      --user-data-dir="$profile" --window-size=1200,2400 --screenshot="$work/report.png" "file://$work/report.html" >/dev/null 2>&1
    rm -rf "$profile"
    [ -s report.png ] || fail "chromium drew no screenshot"
    [ -n "${MATHC_KEEP_SCREENSHOT:-}" ] && cp report.png "$MATHC_KEEP_SCREENSHOT"
  fi
  ;;
*)
  echo "unknown case $case"
  exit 2
  ;;
esac
[ "$failures" = 0 ] || exit 1
echo "ci_reports $case: ok"
