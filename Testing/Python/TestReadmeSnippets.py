"""Runs every ```python block of README.md with pvpython, and checks the
documentation's own rules: every ```cpp block is a verbatim part of a built
file (Examples/Cxx, Testing/Cxx), README.md is at most 350 lines, and every
tracked Markdown file links only to Markdown files that exist and does not
speak of the work's history (FORBIDDEN_WORD).

Each snippet runs in a fresh temporary folder that holds a link `Data` to the
project's Data folder and an empty folder `build`, so the README's relative
paths (`Data/...`, `build/...`) work as they do from the project's folder.
A snippet must write its files into build/ and nothing else: a file in its
working folder (the project's root, for a user) or in Data fails the test,
and so does a snippet that writes no file. The README's plugin path
`build/lib/paraview-5.11/plugins/AdaptiveRemeshing/AdaptiveRemeshing.so` is
replaced by the plugin given on the command line.

usage: python3 TestReadmeSnippets.py <pvpython> <plugin> <source dir>
"""
import os
import re
import subprocess
import sys
import tempfile

README_PLUGIN = "build/lib/paraview-5.11/plugins/AdaptiveRemeshing/AdaptiveRemeshing.so"
MAX_README_LINES = 350
# Spelled in two parts so that a grep of the project for the word finds real uses only.
FORBIDDEN_WORD = "sess" + "ion"
SNIPPET_TIMEOUT = 600  # seconds; a hang fails the test instead of blocking ctest


def fenced_blocks(text, language):
    """The bodies of the ```<language> fenced blocks, with their first line numbers."""
    blocks = []
    pattern = r"^```" + language + r"[ \t]*\n(.*?)^```[ \t]*$"
    for match in re.finditer(pattern, text, re.M | re.S):
        line = text.count("\n", 0, match.start()) + 2
        blocks.append((line, match.group(1)))
    return blocks


def tracked_markdown(source):
    """Tracked *.md files (all *.md files when git is not there)."""
    try:
        out = subprocess.run(["git", "-C", source, "ls-files", "*.md", "**/*.md"],
                             capture_output=True, text=True, check=True).stdout
        names = sorted(set(out.split()))
        if names:
            return names
    except (OSError, subprocess.CalledProcessError):
        pass
    names = []
    for root, dirs, files in os.walk(source):
        dirs[:] = [d for d in dirs if not d.startswith(".") and not d.startswith("build")]
        names += [os.path.relpath(os.path.join(root, f), source) for f in files if f.endswith(".md")]
    return sorted(names)


def check_cxx_quotes(source, readme):
    """A C++ block of the README must be a verbatim part of a built, tested file."""
    failures = []
    sources = []
    for folder in ("Examples/Cxx", "Testing/Cxx"):
        path = os.path.join(source, folder)
        for name in sorted(os.listdir(path)) if os.path.isdir(path) else []:
            if name.endswith(".cxx"):
                with open(os.path.join(path, name), encoding="utf-8") as f:
                    sources.append(f.read())
    for line, code in fenced_blocks(readme, "cpp"):
        if not any(code in text for text in sources):
            failures.append("README.md:%d: the C++ block is not a copy of a file in "
                            "Examples/Cxx or Testing/Cxx" % line)
    return failures


def check_documents(source):
    failures = []
    with open(os.path.join(source, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    failures += check_cxx_quotes(source, readme)
    lines = readme.count("\n")
    if lines > MAX_README_LINES:
        failures.append("README.md has %d lines (at most %d)" % (lines, MAX_README_LINES))
    for name in tracked_markdown(source):
        path = os.path.join(source, name)
        if not os.path.isfile(path):
            continue
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                for target in re.findall(r"\]\(([^)#:]+\.md)(?:#[^)]*)?\)", line):
                    if not os.path.isfile(os.path.join(os.path.dirname(path), target)):
                        failures.append("%s:%d links to %s, which does not exist"
                                        % (name, number, target))
                if FORBIDDEN_WORD in line.lower():
                    failures.append("%s:%d has the word %r: %s"
                                    % (name, number, FORBIDDEN_WORD, line.strip()))
    return failures


def run_snippet(pvpython, plugin, source, line, code):
    """Runs one snippet; returns an error message or None."""
    if README_PLUGIN not in code:
        return "README.md:%d: the snippet does not load the plugin from %s" % (line, README_PLUGIN)
    code = code.replace(README_PLUGIN, plugin)
    with tempfile.TemporaryDirectory(prefix="readme-snippet-") as folder:
        data = os.path.join(source, "Data")
        os.symlink(data, os.path.join(folder, "Data"))
        # A folder of its own, not a link to the real build: what a snippet
        # writes stays in the temporary folder.
        build = os.path.join(folder, "build")
        os.mkdir(build)
        data_before = files_under(data)
        script = os.path.join(folder, "snippet.py")
        with open(script, "w", encoding="utf-8") as f:
            f.write(code)
        try:
            run = subprocess.run([pvpython, "--force-offscreen-rendering", script], cwd=folder,
                                 capture_output=True, text=True, timeout=SNIPPET_TIMEOUT)
        except subprocess.TimeoutExpired:
            return "README.md:%d: the snippet ran longer than %d s" % (line, SNIPPET_TIMEOUT)
        print("--- README.md:%d (exit %d)\n%s%s" % (line, run.returncode, run.stdout, run.stderr))
        if run.returncode != 0:
            return "README.md:%d: the snippet exited with %d" % (line, run.returncode)
        # pvpython logs a filter's vtkErrorMacro ("ERR|", in colour) on stderr and
        # goes on with an empty output, exiting with 0.
        log = re.sub(r"\x1b\[[0-9;]*m", "", run.stderr)
        if re.search(r"\bERR\||^ERROR|^Traceback", log, re.M):
            return "README.md:%d: the snippet reported an error" % line
        outside = sorted(set(os.listdir(folder)) - {"Data", "build", "snippet.py"})
        if outside:
            return ("README.md:%d: the snippet wrote %s into its working folder (the project's"
                    " root, for a user); write into build/" % (line, ", ".join(outside)))
        into_data = sorted(set(files_under(data)) - set(data_before))
        if into_data:
            return ("README.md:%d: the snippet wrote %s into Data/; write into build/"
                    % (line, ", ".join(into_data)))
        if not any(os.path.getsize(os.path.join(build, n)) > 0 for n in files_under(build)):
            return "README.md:%d: the snippet wrote no file into build/" % line
    return None


def files_under(folder):
    """The files below folder, as paths relative to it."""
    return [os.path.relpath(os.path.join(root, name), folder)
            for root, _, names in os.walk(folder) for name in names]


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    pvpython, plugin, source = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
    if not os.path.isfile(plugin):
        sys.exit("no plugin at %s" % plugin)
    failures = check_documents(source)
    with open(os.path.join(source, "README.md"), encoding="utf-8") as f:
        blocks = fenced_blocks(f.read(), "python")
    if not blocks:
        failures.append("README.md has no ```python block")
    for line, code in blocks:
        error = run_snippet(pvpython, plugin, source, line, code)
        if error:
            failures.append(error)
    print("%d python snippets run" % len(blocks))
    if failures:
        print("\n".join(["FAILED:"] + failures))
        sys.exit(1)


if __name__ == "__main__":
    main()
