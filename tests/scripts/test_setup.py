"""scripts/setup.sh's package list: the browser test's packages are the test command's, not the
main job's (issue 46: the main job installed chromium and opens no browser)."""
import os
import subprocess

SCRIPTS = os.path.join(os.path.dirname(__file__), "..", "..", "scripts")
BROWSER = {"chromium", "chromium-driver", "python3-selenium"}


def listed(*flags):
    out = subprocess.run(["bash", os.path.join(SCRIPTS, "setup.sh"), "--list", *flags], check=True,
                         capture_output=True, text=True).stdout
    return set(out.split())


def build_call(script):
    """The arguments the script gives scripts/build.sh."""
    for line in open(os.path.join(SCRIPTS, script)):
        line = line.split("#")[0].strip()
        if line.startswith("./scripts/build.sh"):
            return line.split()[1:]
    raise AssertionError(script + " does not call scripts/build.sh")


def test_the_browser_packages_are_the_tests_only():
    every, without = listed(), listed("--no-browser")
    assert BROWSER <= every and "libtorch-dev" in every
    assert not BROWSER & without and "libtorch-dev" in without
    assert "--no-browser" in build_call("main.sh")
    assert "--no-browser" not in build_call("test.sh")


def test_a_bad_option_is_one_line_and_exit_2():
    r = subprocess.run(["bash", os.path.join(SCRIPTS, "setup.sh"), "--browserless"], capture_output=True, text=True)
    assert r.returncode == 2
    assert r.stderr.strip().count("\n") == 0 and "--browserless" in r.stderr
