"""Checks that a `camanim regress --junit` file is well-formed JUnit XML.

Usage: check_junit.py FILE [--min-tests N]. Parses with xml.etree, checks the
element structure and that the counts in the attributes match the children.
Exit code 0 ok, 1 a check failed.
"""
import sys
import xml.etree.ElementTree as ET


def main(argv):
    path = argv[1]
    min_tests = int(argv[argv.index("--min-tests") + 1]) if "--min-tests" in argv else 1
    root = ET.parse(path).getroot()  # raises on malformed XML
    assert root.tag == "testsuites", f"root is <{root.tag}>, expected <testsuites>"
    total = failures = 0
    for suite in root:
        assert suite.tag == "testsuite", f"<{suite.tag}> inside <testsuites>"
        cases = list(suite)
        assert all(c.tag == "testcase" for c in cases), "only <testcase> inside <testsuite>"
        failed = sum(1 for c in cases if c.find("failure") is not None)
        assert int(suite.get("tests")) == len(cases), f"{suite.get('name')}: tests attribute"
        assert int(suite.get("failures")) == failed, f"{suite.get('name')}: failures attribute"
        for c in cases:
            assert c.get("name") and c.get("classname"), "testcase without name or classname"
            float(c.get("time"))
        total += len(cases)
        failures += failed
    assert int(root.get("tests")) == total and int(root.get("failures")) == failures, "<testsuites> counts"
    assert total >= min_tests, f"{total} tests, expected at least {min_tests}"
    print(f"{path}: well-formed JUnit XML, {len(root)} suites, {total} tests, {failures} failures")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except (AssertionError, ET.ParseError, TypeError, ValueError) as error:
        print(f"{sys.argv[1]}: {error}", file=sys.stderr)
        sys.exit(1)
