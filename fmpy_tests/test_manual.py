"""The manual's commands, as printed: every ```sh and ```python block of
README.md and docs/*.md runs here, on the built tree, in a new login shell
(so `driveby` must be where a shell finds it), README first and each page's
blocks in their order. A renamed option, a broken script or a moved output
fails here.

Two kinds of block do not run, and each says so in its page with a comment
on the line before it:
- `<!-- usage -->`: a command's synopsis. Its command must exist and every
  option it names must be one that its `--help` (`driveby COMMAND --help`,
  a script's own) lists.
- `<!-- not run: WHY -->`: a template or a command this suite cannot run
  (the test command itself, minutes-long benchmarks). Counted, and the
  count may only shrink (MAX_NOT_RUN).
"""
import os
import re
import subprocess

import pytest

from conftest import TOP

# The blocks that neither run nor are checked against --help.
MAX_NOT_RUN = 5
# The README's commands come first: they write the data (out/) the pages use.
PAGES = ["README.md"] + sorted(
    os.path.join("docs", f) for f in os.listdir(os.path.join(TOP, "docs")) if f.endswith(".md"))

FENCE = re.compile(r"^```(\w*)\s*$")
MARK = re.compile(r"^<!--\s*(usage|not run:\s*(.+?))\s*-->\s*$")


def blocks(page):
    """(line, language, mark, why, text) of every fenced block of `page`;
    mark is 'usage', 'not run' or None."""
    with open(os.path.join(TOP, page)) as f:
        lines = f.read().splitlines()
    out, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start, lang = i, m.group(1)
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        mark = MARK.match(lines[start - 1]) if start > 0 else None
        kind = None if mark is None else ("usage" if mark.group(1) == "usage" else "not run")
        why = mark.group(2) if mark and kind == "not run" else None
        out.append((start + 1, lang, kind, why, "\n".join(lines[start + 1:j])))
        i = j + 1
    return out


def shell_env():
    """The environment of a new shell on this machine: none of the test
    command's own settings."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("FMU_DIR", "DRIVEBY_FMU_DIR", "DRIVEBY_MEASURED", "VIRTUAL_ENV")}
    return env


def run_block(page, line, lang, text):
    if lang == "sh":
        # A login shell reads ~/.profile, as a user's new terminal does.
        args = ["bash", "-l", "-c", "set -eo pipefail\n" + text]
    else:
        args = [os.path.join(TOP, ".venv", "bin", "python"), "-c", text]
    r = subprocess.run(args, cwd=TOP, env=shell_env(), capture_output=True, text=True, timeout=1200)
    assert r.returncode == 0, (
        f"{page}:{line}: exit {r.returncode}\n--- block\n{text}\n--- stdout (tail)\n"
        f"{r.stdout[-3000:]}\n--- stderr (tail)\n{r.stderr[-3000:]}")


OPTION = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")


def check_usage(page, line, text):
    """The synopsis's command exists and each option it names is listed by
    the command's --help."""
    words = text.split()
    assert words, f"{page}:{line}: an empty synopsis"
    if words[0] == "driveby":
        command = f"driveby {words[1]}"
    elif words[0].endswith("python"):
        command = f"{words[0]} {words[1]}"
    else:
        command = words[0]
    r = subprocess.run(["bash", "-l", "-c", f"{command} --help"], cwd=TOP, env=shell_env(),
                       capture_output=True, text=True)
    assert r.returncode == 0, f"{page}:{line}: {command} --help: {r.stderr}"
    listed = set(OPTION.findall(r.stdout))
    named = set(OPTION.findall(text))
    missing = sorted(named - listed)
    assert not missing, f"{page}:{line}: driveby {command} has no option {', '.join(missing)}"


@pytest.mark.parametrize("page", PAGES)
def test_page_commands_run_as_printed(page):
    ran = 0
    for line, lang, kind, _, text in blocks(page):
        if lang not in ("sh", "python"):
            continue
        if kind == "usage":
            check_usage(page, line, text)
        elif kind is None:
            run_block(page, line, lang, text)
            ran += 1
    print(f"{page}: {ran} blocks ran")


def test_few_blocks_are_not_run():
    """Every block that does not run says why, and there are few."""
    skipped = [(page, line, why) for page in PAGES
               for line, lang, kind, why, _ in blocks(page) if kind == "not run"]
    for page, line, why in skipped:
        print(f"not run: {page}:{line}: {why}")
    assert len(skipped) <= MAX_NOT_RUN, skipped
    # A mark stands before a block of commands, nowhere else.
    for page in PAGES:
        with open(os.path.join(TOP, page)) as f:
            lines = f.read().splitlines()
        for k, l in enumerate(lines):
            if MARK.match(l):
                assert k + 1 < len(lines) and FENCE.match(lines[k + 1]) and \
                    FENCE.match(lines[k + 1]).group(1) in ("sh", "python"), \
                    f"{page}:{k + 1}: a mark with no command block after it"


def test_every_block_names_its_language():
    """Every fenced block says what it holds (```sh, ```python, ```text, ...),
    so no command hides from the runner in an unmarked block; and a ```text
    block (output, a diagram) does not open with a command."""
    for page in PAGES:
        for line, lang, _, _, text in blocks(page):
            assert lang, f"{page}:{line}: a block with no language: ```sh, ```python or ```text"
            first = text.strip().splitlines()[0] if text.strip() else ""
            assert lang != "text" or not re.match(r"^(\./\S|driveby [a-z-]|cargo [a-z]|\.venv/)", first), \
                f"{page}:{line}: a command in a ```text block: mark it ```sh"


def test_driveby_sh_runs_every_form_its_header_shows():
    """The forms driveby.sh's header gives (`#   ./driveby.sh ...`), each as
    a user types it: it succeeds and a case writes its figure."""
    with open(os.path.join(TOP, "driveby.sh")) as f:
        forms = [l[1:].strip() for l in f if l.startswith("#   ./driveby.sh")]
    assert len(forms) >= 3 and "./driveby.sh --help" in forms, forms
    for form in forms:
        r = subprocess.run(["bash", "-l", "-c", form], cwd=TOP, env=shell_env(),
                           capture_output=True, text=True, timeout=1200)
        assert r.returncode == 0, (form, r.stderr[-2000:])
        if "--help" in form:
            assert "Usage: driveby" in r.stdout, r.stdout
        else:
            assert "-> out/" in r.stdout, (form, r.stdout[-2000:])
