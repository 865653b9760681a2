"""Runs camanim on every hostile case (make_cases.py) and on each file of the
shared glTF corpus, and checks the guarantees of docs/reliability.md: exit 0
(rendered) or exit 2 with one line naming the input and no output file; never
a signal, a sanitizer report, more than 10 s or more than 2 GiB.

usage: run_cases.py CAMANIM WORK_DIR [CORPUS_DIR]
(CAMANIM_HOSTILE_ONLY=text runs only the cases whose name contains text.)"""
import concurrent.futures
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_cases  # noqa: E402

TIMEOUT_S = float(os.environ.get("CAMANIM_HOSTILE_TIMEOUT", "10"))
MAX_RSS_KIB = 2 * 1024 * 1024


def run(command, cwd):
    """(exit code or None on timeout, stderr, max RSS in KiB, seconds)."""
    start = time.monotonic()
    with open(os.path.join(cwd, "stderr.txt"), "w+b") as err:
        process = subprocess.Popen(command, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=err)
        deadline = start + TIMEOUT_S
        while True:
            pid, status, usage = os.wait4(process.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() > deadline:
                process.kill()
                os.wait4(process.pid, 0)
                return None, "", 0, TIMEOUT_S
            time.sleep(0.01)
        err.seek(0)
        text = err.read().decode("utf-8", "replace")
    code = os.waitstatus_to_exitcode(status)
    return code, text, usage.ru_maxrss, time.monotonic() - start


def check(case, camanim):
    name, scene, path, expect, folder = case
    out = os.path.join(folder, "out")
    command = [camanim, "render", scene, path, "-o", os.path.join(out, "frame_####.png"), "--frames", "0",
               "--integrator", "eyelight", "--threads", "1"]
    code, stderr, rss, seconds = run(command, folder)
    problems = []
    if code is None:
        problems.append("no exit within %g s" % TIMEOUT_S)
    elif code < 0:
        problems.append("killed by signal %d" % -code)
    elif code not in (0, 2):
        problems.append("exit code %d" % code)
    if "Sanitizer" in stderr or "runtime error:" in stderr:
        problems.append("sanitizer report")
    if rss > MAX_RSS_KIB:
        problems.append("RSS %d MiB" % (rss // 1024))
    if code == 2:
        lines = [line for line in stderr.splitlines() if line and not line.startswith("warning:")]
        if len(lines) != 1:
            problems.append("%d error lines" % len(lines))
        elif os.path.basename(scene) not in lines[0] and os.path.basename(path) not in lines[0]:
            problems.append("the error names neither input")
        if os.path.isdir(out) and os.listdir(out):
            problems.append("left output files: %s" % os.listdir(out))
    if expect == "error" and code == 0:
        problems.append("accepted (exit 0), expected exit 2")
    if expect == "ok" and code == 2:
        problems.append("refused, expected a render")
    return name, code, seconds, problems, stderr.strip().splitlines()[-1:] if stderr.strip() else []


def main():
    camanim, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    corpus = sys.argv[3] if len(sys.argv) > 3 else ""
    shutil.rmtree(work, ignore_errors=True)
    good_scene = make_cases.write_case(os.path.join(work, "common"), "triangle.gltf", make_cases.triangle_gltf())
    good_path = make_cases.write_case(os.path.join(work, "common"), "path.json",
                                      make_cases.path_json(make_cases.GOOD_KEYS))
    cases = []
    for name, content, expect in make_cases.scene_cases():
        folder = os.path.join(work, "scene_" + name)
        cases.append(("scene/" + name, make_cases.write_case(folder, name + ".gltf", content), good_path, expect, folder))
    for name, content, expect in make_cases.path_cases():
        folder = os.path.join(work, "path_" + name)
        cases.append(("path/" + name, good_scene, make_cases.write_case(folder, name + ".json", content), expect, folder))
    if corpus:
        if not os.path.isdir(corpus):
            if os.environ.get("CI"):
                print("corpus %s is missing (CI is set)" % corpus)
                return 1
            print("corpus %s is missing; skipped" % corpus)
        else:
            for root, _, files in sorted(os.walk(corpus)):
                for file in sorted(files):
                    if file.endswith((".gltf", ".glb")):
                        relative = os.path.relpath(os.path.join(root, file), corpus)
                        folder = os.path.join(work, "corpus_" + relative.replace("/", "_"))
                        os.makedirs(folder)
                        cases.append(("corpus/" + relative, os.path.join(root, file), good_path, "either", folder))
    only = os.environ.get("CAMANIM_HOSTILE_ONLY")  # a substring of case names, for reruns
    if only:
        cases = [case for case in cases if only in case[0]]
    failures = 0
    counts = {0: 0, 2: 0}
    slowest = (0.0, "")
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        for name, code, seconds, problems, last in pool.map(lambda c: check(c, camanim), cases):
            if code in counts:
                counts[code] += 1
            slowest = max(slowest, (seconds, name))
            if problems:
                failures += 1
                print("FAIL %s: %s | %s" % (name, "; ".join(problems), " ".join(last)))
    print("%d cases: %d rendered, %d refused with one line, %d failed; slowest %.1f s (%s)"
          % (len(cases), counts[0], counts[2], failures, slowest[0], slowest[1]))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
