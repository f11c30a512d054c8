"""No test includes a header of benchmarks/ or links a library or executable defined there: the
tests stand on the libraries (and ground_truth/), never on the studies they check.

usage: tests_link_no_benchmarks.py SOURCE_DIR"""
import pathlib
import re
import sys


def main():
    source = pathlib.Path(sys.argv[1])
    benchmarks = source / "benchmarks"
    headers = {str(h.relative_to(benchmarks)) for h in benchmarks.rglob("*.hpp")}
    cmake = (benchmarks / "CMakeLists.txt").read_text()
    targets = set(re.findall(r"add_(?:library|executable)\(\s*([\w-]+)", cmake))
    targets |= set(re.search(r"set\(MODOPT_STUDIES([^)]*)\)", cmake).group(1).split())
    problems = []
    sources = [p for p in (source / "tests").rglob("*") if p.suffix in (".cpp", ".hpp")]
    for path in sources:
        for n, line in enumerate(path.read_text().splitlines(), 1):
            included = re.match(r'\s*#\s*include\s*"([^"]+)"', line)
            if included and included.group(1) in headers:
                problems.append(f"{path.relative_to(source)}:{n}: includes benchmarks/{included.group(1)}")
    lists = list((source / "tests").rglob("CMakeLists.txt"))
    for path in lists:
        for n, line in enumerate(path.read_text().splitlines(), 1):
            linked = re.match(r"\s*target_link_libraries\(\s*\S+\s+(.*)", line)
            if linked and any(t in linked.group(1).replace(")", " ").split() for t in targets):
                problems.append(f"{path.relative_to(source)}:{n}: links a target of benchmarks/: {line.strip()}")
    if problems:
        print("\n".join(problems))
        sys.exit(1)
    print(f"tests link no benchmarks: ok ({len(sources)} sources and {len(lists)} CMake files; "
          f"{len(headers)} headers and {len(targets)} targets of benchmarks/)")


if __name__ == "__main__":
    main()
