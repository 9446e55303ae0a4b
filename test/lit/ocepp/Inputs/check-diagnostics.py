"""Checks an ocepp diagnostics report: strict UTF-8, valid JSON, and the
fields docs/ocepp.md promises.

    check-diagnostics.py sarif|json REPORT [--exit-code N]

sarif: one SARIF 2.1.0 log whose invocation records exit code N.
json: JSON lines, one diagnostic object per line.
Prints "ok: <n> results" (sarif) or "ok: <n> diagnostics" (json); exits 1
with the reason otherwise.
"""
import json
import sys

LOCATION_KEYS = ("file", "line", "column")


def fail(why):
    sys.exit("check-diagnostics: " + why)


def expect(cond, why):
    if not cond:
        fail(why)


def check_physical(loc, base_ids):
    phys = loc["physicalLocation"]
    art = phys["artifactLocation"]
    uri = art["uri"]
    expect(isinstance(uri, str) and uri, "empty uri")
    expect(not uri.startswith("/"), "a path, not a URI: " + uri)
    if not uri.startswith("file://"):
        expect(art.get("uriBaseId") in base_ids,
               "relative uri without a known uriBaseId: " + uri)
    region = phys.get("region")
    if region is not None:
        expect(isinstance(region["startLine"], int) and region["startLine"] >= 1,
               "bad startLine")
        col = region.get("startColumn")
        expect(col is None or (isinstance(col, int) and col >= 1),
               "bad startColumn")


def check_sarif(log, exit_code):
    expect(isinstance(log.get("$schema"), str), "no $schema")
    expect(log.get("version") == "2.1.0", "version is not 2.1.0")
    runs = log["runs"]
    expect(len(runs) == 1, "not one run")
    run = runs[0]
    driver = run["tool"]["driver"]
    expect(driver["name"] == "ocepp", "driver is not ocepp")
    expect(isinstance(driver["version"], str) and driver["version"],
           "no driver version")
    rule_ids = [r["id"] for r in driver["rules"]]
    expect(len(set(rule_ids)) == len(rule_ids), "duplicate rules")
    expect(run.get("columnKind") in ("utf16CodeUnits", "unicodeCodePoints"),
           "no columnKind")
    base_ids = set(run.get("originalUriBaseIds", {}))
    used = set()
    for res in run["results"]:
        expect(res["ruleId"] in rule_ids, "unknown rule " + res["ruleId"])
        expect(rule_ids[res["ruleIndex"]] == res["ruleId"], "bad ruleIndex")
        used.add(res["ruleId"])
        expect(res["level"] in ("error", "warning", "note", "none"),
               "bad level " + res["level"])
        expect(isinstance(res["message"]["text"], str), "no message text")
        check_physical(res["locations"][0], base_ids)
        for rel in res.get("relatedLocations", []):
            expect(isinstance(rel["message"]["text"], str), "bad related")
            if "physicalLocation" in rel:
                check_physical(rel, base_ids)
    expect(used == set(rule_ids), "rules that no result uses")
    inv = run["invocations"][0]
    expect(inv["exitCode"] == exit_code,
           "exitCode %s, ocepp exited %s" % (inv["exitCode"], exit_code))
    expect(inv["executionSuccessful"] is (exit_code == 0),
           "executionSuccessful does not match the exit code")
    for note in inv.get("toolExecutionNotifications", []):
        expect(isinstance(note["message"]["text"], str), "bad notification")
        expect(note["level"] in ("error", "warning", "note", "none"),
               "bad notification level")
    print("ok: %d results" % len(run["results"]))


def check_json_object(obj, what):
    for key in LOCATION_KEYS + ("severity", "message", "id"):
        expect(key in obj, "%s without '%s'" % (what, key))
    expect(obj["file"] is None or isinstance(obj["file"], str), "bad file")
    for key in ("line", "column"):
        expect(obj[key] is None or isinstance(obj[key], int), "bad " + key)
    expect(obj["severity"] in ("error", "fatal", "warning", "note", "remark"),
           "bad severity")
    expect(isinstance(obj["message"], str), "bad message")


def check_json_lines(text):
    lines = text.splitlines()
    for line in lines:
        obj = json.loads(line)
        check_json_object(obj, "diagnostic")
        expect("flag" in obj and "includeStack" in obj and "notes" in obj,
               "diagnostic without flag, includeStack or notes")
        for note in obj["notes"]:
            check_json_object(note, "note")
    print("ok: %d diagnostics" % len(lines))


def main():
    kind, path = sys.argv[1], sys.argv[2]
    exit_code = 0
    if len(sys.argv) > 4 and sys.argv[3] == "--exit-code":
        exit_code = int(sys.argv[4])
    with open(path, "rb") as f:
        try:
            text = f.read().decode("utf-8")  # strict: no invalid UTF-8
        except UnicodeDecodeError as e:
            fail("not UTF-8: %s" % e)
    try:
        if kind == "sarif":
            check_sarif(json.loads(text), exit_code)
        else:
            check_json_lines(text)
    except (ValueError, KeyError, IndexError, TypeError) as e:
        fail("%s: %r" % (type(e).__name__, e))


main()
