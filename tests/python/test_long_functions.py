"""scripts/long_functions.py: what it counts as a function, its allow-list and its exit status."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR

SCRIPT = os.path.join(SOURCE_DIR, "scripts", "long_functions.py")


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def write_source(tmp_path, body_lines):
    """A file with a short function, a namespace, a class body and Long::fn of 2 + body_lines lines."""
    body = "\n".join(f"  x += {i};  // {{ not a brace" for i in range(body_lines))
    text = (f"namespace a {{\nint shortOne(int x) {{ return x; }}\nstruct S {{ int y = 0; }};\n"
            f"int Long::fn(int x) const {{\n{body}\n  return x;\n}}\n}}  // namespace a\n")
    path = tmp_path / "f.cpp"
    path.write_text(text)
    return str(path)


def test_over_the_limit_fails_and_names_the_function(tmp_path):
    path = write_source(tmp_path, 80)  # 80 body lines + signature + return + brace = 83
    r = run(path)
    assert r.returncode == 1, r.stdout
    assert f"   83  {path}:4  Long::fn" in r.stdout
    assert "1 function(s) over 80 lines, 1 not allowed" in r.stdout


def test_at_the_limit_passes(tmp_path):
    path = write_source(tmp_path, 77)  # 80 lines exactly
    r = run(path)
    assert r.returncode == 0, r.stdout
    assert "0 function(s) over 80 lines" in r.stdout


def test_allow_list_and_limit(tmp_path):
    path = write_source(tmp_path, 80)
    r = run("--allow", "Long::fn", path)
    assert r.returncode == 0, r.stdout
    assert "Long::fn  (allowed)" in r.stdout
    assert run("--allow", "Other::fn", path).returncode == 1
    assert run("--limit", "100", path).returncode == 0
    r = run("--allow", "Gone::fn", "--limit", "100", path)
    assert r.returncode == 0 and "note: Gone::fn is allowed but not over 100 lines" in r.stdout


def test_bad_arguments(tmp_path):
    for args in (["--limit"], ["--limit", "0"], ["--limit", "x"], ["--bogus"], [str(tmp_path / "missing")]):
        r = run(*args)
        assert r.returncode == 2 and r.stderr.startswith("long_functions: "), (args, r.stderr)
