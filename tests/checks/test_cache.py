"""The content-hash cache: verdicts are reused only while nothing they depend on changed."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

from reentry_exams.checks.cache import FORMAT, CheckCache
from reentry_exams.checks.plan import plan
from reentry_exams.cli import main
from reentry_exams.cli.unchanged import Run, record
from reentry_exams.document import read_document
from reentry_exams.pipeline import verify
from reentry_exams.seal import Seal

from ..conftest import EXAM, ROOT, inserted_above

DOC = "```{equation} (1)\n:1: gliding/eom[1]\nm\\frac{dV}{dt} = -D - mg\\sin(\\gamma)\n```\n"


def _verify(path: Path, build: Path, *extra: str) -> int:
    return main(
        [
            "verify",
            "--quiet",
            "-j",
            "1",
            "--root",
            str(ROOT),
            "--build-dir",
            str(build),
            *extra,
            str(path),
        ]
    )


def test_a_second_run_reuses_the_verdicts_and_agrees(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    first = (build / "test-exam" / "verification.json").read_text()
    assert "from the cache" not in capsys.readouterr().err
    _record(build).unlink()  # else the run is answered from its record, checking nothing
    assert _verify(path, build) == 0
    assert "verdicts from the cache: derivations, test-exam" in capsys.readouterr().err
    assert (build / "test-exam" / "verification.json").read_text() == first


def test_an_edit_is_checked_again(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    capsys.readouterr()
    write_doc(DOC.replace("-D - mg", "-D + mg"))
    assert _verify(path, build) == 1
    err = capsys.readouterr().err
    assert "verdicts from the cache: derivations\n" in err  # the steps did not change
    data = json.loads((build / "test-exam" / "verification.json").read_text())
    assert [c["status"] for c in data["checks"] if c["kind"] == "equation"] == ["failed"]
    # A failure is not stored (it may be a time limit on a busy machine): checked again.
    assert _verify(path, build) == 1
    assert "test-exam" not in capsys.readouterr().err.split("from the cache:")[-1].split("\n")[0]


def test_a_moved_document_reuses_its_verdicts_and_says_where_it_now_is(
    write_doc, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    moved = tmp_path / "elsewhere" / path.name
    moved.parent.mkdir()
    moved.write_bytes(path.read_bytes())
    capsys.readouterr()
    _record(build).unlink()
    assert _verify(moved, build) == 0
    assert "verdicts from the cache: derivations, test-exam" in capsys.readouterr().err
    data = json.loads((build / "test-exam" / "verification.json").read_text())
    places = {c["where"].rpartition(":")[0] for c in data["checks"] if c["kind"] != "step"}
    assert places == {moved.as_posix()}


def test_no_cache_checks_everything(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    assert _verify(path, build, "--no-cache") == 0
    assert "from the cache" not in capsys.readouterr().err


TWO = DOC + "\nSome prose between the two.\n\n" + DOC.replace("(1)", "(2)")
PARTS = re.compile(r"\((\d+) of (\d+) parts from the cache\)")


def _record(build: Path) -> Path:
    return build / ".cache" / "last-verify.json"


def test_an_unchanged_run_is_answered_from_its_record_without_sympy(
    write_doc, tmp_path: Path
) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    first = (build / "test-exam" / "verification.json").read_bytes()
    arguments = ["verify", "--quiet", "-j", "1", "--root", str(ROOT), "--build-dir", str(build)]
    program = (
        "import sys\nfrom reentry_exams.cli import main\n"
        f"status = main({[*arguments, str(path)]!r})\n"
        "print(status, *(name in sys.modules for name in ('sympy', 'matplotlib', 'jinja2')))"
    )
    done = subprocess.run(
        [sys.executable, "-c", program], capture_output=True, text=True, check=True, cwd=ROOT
    )
    assert done.stdout.splitlines()[-1] == "0 False False False", done.stdout + done.stderr
    assert "unchanged since the last run" in done.stderr
    assert (build / "test-exam" / "verification.json").read_bytes() == first


def test_an_output_changed_since_the_record_is_written_again(
    write_doc, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    target = build / "test-exam" / "verification.json"
    first = target.read_bytes()
    target.write_text("{}")
    capsys.readouterr()
    assert _verify(path, build) == 0
    assert "unchanged since the last run" not in capsys.readouterr().err
    assert target.read_bytes() == first


def test_an_edited_equation_reruns_only_its_block(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(TWO), tmp_path / "build"
    assert _verify(path, build) == 0
    capsys.readouterr()
    write_doc(TWO.replace("-D - mg", "-D-mg", 1))  # the first equation, respaced
    assert _verify(path, build) == 0
    found = PARTS.search(capsys.readouterr().err)
    assert found is not None and int(found[1]) == int(found[2]) - 1


def test_a_prose_edit_reruns_no_check(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(TWO), tmp_path / "build"
    assert _verify(path, build) == 0
    first = json.loads((build / "test-exam" / "verification.json").read_text())
    capsys.readouterr()
    write_doc(TWO.replace("Some prose", "Other prose"))
    assert _verify(path, build) == 0
    assert "verdicts from the cache: derivations, test-exam" in capsys.readouterr().err
    assert json.loads((build / "test-exam" / "verification.json").read_text()) == first


def test_a_corrupt_cache_entry_is_ignored_and_computed_again(
    write_doc, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(TWO), tmp_path / "build"
    assert _verify(path, build) == 0
    first = (build / "test-exam" / "verification.json").read_bytes()
    _record(build).unlink()
    entries = sorted((build / ".cache").glob("checks-*.json"))
    entries[0].write_text(entries[0].read_text()[:40])  # truncated
    spoiled = f'{{"format": {FORMAT}, "parts": [["x"]], "reads": []}}'.encode()  # no record
    entries[1].write_bytes(Seal.of_user().sealed(entries[1].name, spoiled))  # though sealed
    capsys.readouterr()
    assert _verify(path, build) == 0
    assert "parts from the cache" in capsys.readouterr().err  # those two computed again
    assert (build / "test-exam" / "verification.json").read_bytes() == first


def test_the_real_exam_reads_the_same_from_the_cache_as_computed(
    real_build: Path, warm_cache, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    """The session's cold build filled a cache; a copy of the exam elsewhere reads every
    verdict from it, byte for byte what was computed."""
    folder = tmp_path / "solutions"
    folder.mkdir()
    for source in EXAM.parent.glob(f"{EXAM.stem}.*"):
        (folder / source.name).write_bytes(source.read_bytes())
    path, build = folder / EXAM.name, tmp_path / "build"
    cache = warm_cache()
    assert _verify(path, build, "--cache-dir", str(cache)) == 0
    assert f"verdicts from the cache: derivations, {EXAM.stem}" in capsys.readouterr().err
    computed = (real_build / EXAM.stem / "verification.json").read_text(encoding="utf-8")
    here = EXAM.relative_to(ROOT).as_posix()
    moved = (build / EXAM.stem / "verification.json").read_text(encoding="utf-8")
    assert moved == computed.replace(f'"{here}:', f'"{path.as_posix()}:')


def test_no_cache_neither_reads_nor_writes_records(write_doc, tmp_path: Path) -> None:
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build, "--no-cache") == 0
    assert not _record(build).exists()


def test_entries_no_key_reaches_are_pruned_after_a_run_over_every_document(
    write_doc, tmp_path: Path
) -> None:  # type: ignore[no-untyped-def]
    cache = CheckCache(tmp_path / "cache", ROOT, 20.0)
    cache.put("kept", [(0, [])])
    cache.put("stale", [(0, [])])
    fresh = CheckCache(tmp_path / "cache", ROOT, 20.0)
    assert fresh.get("kept") == [(0, [])]
    fresh.prune()
    assert [p.name for p in (tmp_path / "cache").iterdir()] == ["checks-kept.json"]


def test_a_record_that_is_not_one_is_a_full_run(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    seal, name = Seal.of_user(), _record(build).name
    opened = seal.opened(name, _record(build).read_bytes())
    assert opened is not None
    record = json.loads(opened)
    for outputs in ([], {"/etc/passwd": "x"}, {"../elsewhere": "x"}):
        # Sealed as this user's own: what is checked is the record, not its seal.
        _record(build).write_bytes(
            seal.sealed(name, json.dumps({**record, "outputs": outputs}).encode())
        )
        capsys.readouterr()
        assert _verify(path, build) == 0
        assert "unchanged since the last run" not in capsys.readouterr().err


def test_a_run_whose_inputs_changed_while_it_ran_is_not_recorded(tmp_path: Path) -> None:
    build = tmp_path / "build"
    before, after = Run("verify", build, "old bytes"), Run("verify", build, "new bytes")
    record(before, [], ["a line"], 0, after)
    assert not before.path.exists()
    record(before, [], ["a line"], 0, before)
    assert before.path.exists()


def test_a_recorded_output_that_is_no_longer_a_file_is_a_full_run(
    write_doc, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    target = build / "test-exam" / "verification.json"
    target.unlink()
    os.mkfifo(target)  # reading it would block: it is not read
    capsys.readouterr()
    assert _verify(path, build) == 0
    assert "unchanged since the last run" not in capsys.readouterr().err


SKIP = (
    "```{equation} (30)\n:1: skipping/velocity-law\n:2: @v-low-1 | @v-low-1\n"
    "V = V_E \\cdot \\exp\\left(-\\frac{(\\gamma - \\gamma_E)}{\\frac{L}{D}}\\right)\n"
    "V = 8000 \\cdot \\exp\\left(-\\frac{(0 - -0.262rad)}{1}\\right) = 6157m/s\n```\n\n"
    "```{number} 6157m/s\n:id: v-low-1\n:formula: skipping.velocity\n"
    ":with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD\n```\n\n"
    "```{equation} (31)\n:1: gliding/eom[1]\nm\\frac{dV}{dt} = -D - mg\\sin(\\gamma)\n```\n"
)


def _statuses(build: Path) -> dict[str, str]:
    data = json.loads((build / "test-exam" / "verification.json").read_text())
    return {c["id"]: c["status"] for c in data["checks"] if c["kind"] != "step"}


def test_an_edited_input_reruns_only_what_reads_it(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(SKIP), tmp_path / "build"
    assert _verify(path, build) == 0
    assert set(_statuses(build).values()) == {"verified"}
    # V_E is read by the number and by the line that substitutes it, not by (31).
    text = path.read_text(encoding="utf-8").replace("V_E | 8000 m/s", "V_E | 9000 m/s")
    path.write_text(text, encoding="utf-8")
    capsys.readouterr()
    assert _verify(path, build) == 1
    err = capsys.readouterr().err
    # From the cache: the steps of the derivations it names (skipping, 1 part) and (31);
    # not (30), not the number.
    assert "(3 of 5 parts from the cache)" in err
    statuses = _statuses(build)
    assert statuses["answer-v-low-1"] == "failed"
    assert statuses["equation-30-2-1"] == "failed"  # 8000 is no longer V_E
    assert statuses["equation-31-1-1"] == "verified"
    # Back to 8000: the cache gives what a fresh check gives.
    write_doc(SKIP)
    _record(build).unlink(missing_ok=True)
    assert _verify(path, build) == 0
    cached = _statuses(build)
    assert _verify(path, build, "--no-cache") == 0
    assert _statuses(build) == cached


#: A verdict of each kind that the cache keeps (a failed one it does not): relations in two
#: paragraphs, one of them read from the inputs and one quoting a number, an equation, a
#: claim whose reason writes a relation, and the number.
MOVED = r"""The entry: $V_E = 8000 m/s${=input V_E}, and
$D = D${=identity} twice: $D = D${=identity}.

Once more $D = D${=identity}.

```{equation} (1)
:1: gliding/eom[1]
m\frac{dV}{dt} = -D - mg\sin(\gamma)
```

```{claim} 1a
:answer: False
:unchecked: a claim whose reason writes a relation
since $L = L${=identity}
```

The lowest point of the skip: $V = 6157m/s${=@v-low}.

```{number} 6157m/s
:id: v-low
:formula: skipping.velocity
:with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD
```
"""


def test_a_paragraph_inserted_above_reuses_every_verdict_where_it_now_stands(
    write_doc, registry, tmp_path: Path
) -> None:  # type: ignore[no-untyped-def]
    """A key holds what a block says, not its line: with a paragraph inserted above, the
    next run computes nothing, and its verdicts are a fresh check's, each line and anchor
    moved with its block."""
    cache = CheckCache(tmp_path / "cache", ROOT, 10.0)
    path = write_doc(MOVED)
    before = read_document(path, registry)
    first = verify([before], registry, ROOT, limit=10.0, jobs=1, cache=cache).checked.of(before)
    path.write_text(inserted_above(path.read_text(encoding="utf-8")), encoding="utf-8")
    after = read_document(path, registry)
    work = plan([after], registry, ROOT, 10.0, cache)
    assert work.tasks == [] and work.cached == ["derivations", "test-exam"]
    reused = work.collect([]).of(after)
    fresh = verify([after], registry, ROOT, limit=10.0, jobs=1).checked.of(after)
    assert reused == fresh
    assert {c.block for c in reused} != {c.block for c in first}  # a paragraph's anchor moved
    assert [c.id for c in reused] == [c.id for c in first]
