#!/usr/bin/python3
"""The READMEs against the tree and the program.

- Every relative link and picture in every README.md resolves: the file or
  folder exists, and an anchor (`file.md#heading`) names a heading there.
- Every command of the top README's Quickstart is a script of the checkout
  that bash can parse (`bash -n`).
- Every `build/vfsim ...` line in a README's code blocks (the top README's
  "The program" among them) parses as a command line: `vfsim --dry-run ...`
  exits 0. --dry-run itself refuses what the parser refuses.

Usage: readme_test.py VFSIM SOURCE_DIR
"""
import os
import re
import shlex
import subprocess
import sys
import unittest

VFSIM = sys.argv[1] if len(sys.argv) > 1 else "build/vfsim"
ROOT = sys.argv[2] if len(sys.argv) > 2 else os.getcwd()

FENCE = re.compile(r"^(```|~~~).*?^\1[ \t]*$", re.S | re.M)
LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")


def readmes():
    for top, dirs, files in os.walk(ROOT):
        dirs[:] = sorted(d for d in dirs if not d.startswith((".", "build")) and d != "__pycache__")
        for f in files:
            if f == "README.md":
                yield os.path.join(top, f)


def slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"`|\*|_(?=\w)|(?<=\w)_", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    seen, out = {}, set()
    with open(path, encoding="utf-8") as f:
        text = FENCE.sub("", f.read())
    for line in text.splitlines():
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if not m:
            continue
        s = slug(m.group(1))
        n = seen.get(s, 0)
        seen[s] = n + 1
        out.add(s if n == 0 else f"{s}-{n}")
    return out


def links(path):
    """(line, target) of every link outside code, in the file's order."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    text = FENCE.sub(lambda m: "\n" * m.group(0).count("\n"), text)
    text = re.sub(r"`[^`\n]*`", "``", text)
    for m in LINK.finditer(text):
        yield text.count("\n", 0, m.start()) + 1, m.group(1)


def section(text, heading):
    m = re.search(r"^## " + re.escape(heading) + r"\s*$(.*?)(?=^## |\Z)", text, re.S | re.M)
    return m.group(1) if m else None


def code_lines(text):
    """The lines of the fenced code blocks, continuation lines joined."""
    out = []
    for block in re.findall(r"^```[^\n]*\n(.*?)^```", text, re.S | re.M):
        joined = re.sub(r"\\\n\s*", " ", block)
        out += [line.strip() for line in joined.splitlines() if line.strip()]
    return out


def vfsim_lines(text):
    return [line for line in code_lines(text) if line.startswith("build/vfsim ")]


def dry_run(line):
    args = shlex.split(line, comments=True)
    return subprocess.run([VFSIM, "--dry-run"] + args[1:], cwd=ROOT, capture_output=True, text=True)


class Links(unittest.TestCase):
    def test_every_relative_link_of_every_readme_resolves(self):
        checked, broken = 0, []
        for readme in readmes():
            here = os.path.dirname(readme)
            for line, target in links(readme):
                if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("//"):
                    continue  # http:, https:, mailto:
                path, _, anchor = target.partition("#")
                where = os.path.normpath(os.path.join(here, path)) if path else readme
                name = f"{os.path.relpath(readme, ROOT)}:{line}: {target}"
                checked += 1
                if not os.path.exists(where):
                    broken.append(f"{name}: no such file or folder")
                elif anchor and where.endswith(".md") and anchor not in anchors(where):
                    broken.append(f"{name}: no heading '#{anchor}' in {os.path.relpath(where, ROOT)}")
        self.assertGreater(checked, 20, "the READMEs' links were not found: is the link pattern broken?")
        self.assertEqual(broken, [], "\n".join(broken))

    def test_the_link_check_finds_a_broken_link(self):
        self.assertEqual(list(links_of("see [a](no/such/file.md) and `[b](code.md)`")), ["no/such/file.md"])
        self.assertEqual(slug("Calibration files (`vfsim calibrate`)"), "calibration-files-vfsim-calibrate")


def links_of(text):
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".md", delete=False) as f:
        f.write(text)
    try:
        return [t for _, t in links(f.name)]
    finally:
        os.unlink(f.name)


class Commands(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
            cls.top = f.read()

    def test_the_quickstart_commands_are_scripts_bash_can_parse(self):
        quick = section(self.top, "Quickstart")
        self.assertIsNotNone(quick, "README.md has no '## Quickstart'")
        commands = code_lines(quick)
        self.assertEqual(commands, ["./tools/reproduce", "./tools/test"])
        for c in commands:
            script = os.path.join(ROOT, c)
            self.assertTrue(os.access(script, os.X_OK), f"{c} is not an executable file")
            r = subprocess.run(["bash", "-n", script], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, f"bash -n {c}: {r.stderr}")

    def test_the_programs_commands_parse(self):
        program = section(self.top, "The program")
        self.assertIsNotNone(program, "README.md has no '## The program'")
        lines = vfsim_lines(program)
        self.assertGreaterEqual(len(lines), 6, "README.md's 'The program' lost its commands")
        for line in lines:
            r = dry_run(line)
            self.assertEqual(r.returncode, 0, f"README.md: {line}\n{r.stdout}{r.stderr}")
            self.assertIn("the command line parses", r.stdout)

    def test_every_readmes_vfsim_commands_parse(self):
        failed = []
        for readme in readmes():
            with open(readme, encoding="utf-8") as f:
                for line in vfsim_lines(f.read()):
                    r = dry_run(line)
                    if r.returncode != 0:
                        failed.append(f"{os.path.relpath(readme, ROOT)}: {line}\n  {r.stderr.strip()}")
        self.assertEqual(failed, [], "\n".join(failed))

    def test_a_dry_run_refuses_what_the_parser_refuses(self):
        for bad in ("build/vfsim run scenarios/paper/translational.yaml --no-such-flag",
                    "build/vfsim sweep scenarios/paper/kd_sweep.yaml --trials 0 -o x",
                    "build/vfsim run",
                    "build/vfsim frobnicate"):
            r = dry_run(bad)
            self.assertEqual(r.returncode, 2, f"{bad}: exit {r.returncode}\n{r.stdout}{r.stderr}")
            self.assertNotIn("the command line parses", r.stdout)

    def test_a_dry_run_writes_nothing(self):
        out = os.path.join(ROOT, "build-readme-test-never-written")
        r = dry_run(f"build/vfsim run scenarios/paper/translational.yaml --name none -o {out}")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
