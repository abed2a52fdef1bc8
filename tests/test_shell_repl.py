"""The interactive shell driven through a pseudo-terminal (pexpect)."""

import os
import sys

import pytest

pexpect = pytest.importorskip("pexpect")

PROMPT = "rqs> "


def start(home):
    env = dict(os.environ, HOME=str(home), TERM="dumb")
    env.pop("RQS_HISTORY", None)
    child = pexpect.spawn(sys.executable, ["-m", "rqs"], env=env,
                          encoding="utf-8", timeout=30, dimensions=(24, 200))
    child.expect_exact(PROMPT)
    return child


def send(child, line):
    child.sendline(line)
    child.expect_exact(PROMPT)
    # Output between the echoed line and the next prompt.
    return child.before.replace("\r\n", "\n").split("\n", 1)[-1]


def test_multiline_proc_and_errors(tmp_path):
    child = start(tmp_path)
    child.sendline("proc add {a b} {")
    child.expect_exact("> ")
    child.sendline("  return [expr {$a + $b}]")
    child.expect_exact("> ")
    child.sendline("}")
    child.expect_exact(PROMPT)
    assert send(child, "add 2 3").strip() == "5"
    assert send(child, "set y").strip() == 'can\'t read "y": no such variable'
    assert send(child, "add 40 2").strip() == "42"
    child.sendline("exit")
    child.expect(pexpect.EOF)


def test_ctrl_c_interrupts_a_running_command(tmp_path):
    child = start(tmp_path)
    child.sendline("set i 0; while 1 {incr i}")
    child.expect(pexpect.TIMEOUT, timeout=1.5)
    child.sendintr()
    child.expect_exact("interrupted")
    child.expect_exact(PROMPT)
    assert send(child, "expr {$i > 0}").strip() == "1"
    assert send(child, "puts still-alive").strip() == "still-alive"
    child.sendeof()
    child.expect(pexpect.EOF)


def test_ctrl_c_works_when_the_shell_was_started_with_sigint_ignored(tmp_path):
    import signal

    env = dict(os.environ, HOME=str(tmp_path), TERM="dumb")
    env.pop("RQS_HISTORY", None)
    child = pexpect.spawn(sys.executable, ["-m", "rqs"], env=env, encoding="utf-8", timeout=30,
                          preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    child.expect_exact(PROMPT)
    child.sendline("set i 0; while 1 {incr i}")
    child.expect(pexpect.TIMEOUT, timeout=1.5)
    child.sendintr()
    child.expect_exact("interrupted")
    child.expect_exact(PROMPT)
    child.sendeof()
    child.expect(pexpect.EOF)


def test_history_persists_and_rqsrc_is_sourced(tmp_path):
    (tmp_path / ".rqsrc").write_text("set greeting hello-from-rqsrc\n")
    child = start(tmp_path)
    assert send(child, "puts $greeting").strip() == "hello-from-rqsrc"
    send(child, "set remembered 12345")
    child.sendline("exit")
    child.expect(pexpect.EOF)
    assert "set remembered 12345" in (tmp_path / ".rqs_history").read_text()

    child = start(tmp_path)
    child.send("\x1b[A\x1b[A")  # two up arrows: past `exit` to the line before it
    child.sendline("")
    child.expect_exact("12345")
    child.expect_exact(PROMPT)
    child.sendline("exit")
    child.expect(pexpect.EOF)


def test_tab_completes_command_names(tmp_path):
    child = start(tmp_path)
    child.send("load_mod\t")
    child.send(" /nonexistent.py\r")
    child.expect_exact("couldn't load module")
    child.expect_exact(PROMPT)
    child.sendline("exit")
    child.expect(pexpect.EOF)
