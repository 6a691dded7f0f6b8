"""smallpert.hashing: the one content-hash rule of the build, the homework build and the
derivation cache, checked against coreutils' sha256sum and hashlib written out by hand."""

import hashlib
import subprocess

from smallpert.hashing import entries_digest, file_digest, files_digest, listing_digest, text_digest


def test_file_digest_is_sha256sum(tmp_path):
    f = tmp_path / "a.bin"
    f.write_bytes(bytes(range(256)) * 3)
    out = subprocess.run(["sha256sum", str(f)], capture_output=True, text=True, check=True).stdout
    assert file_digest(f) == out.split()[0]


def test_entries_are_name_nul_hash_nul_in_order():
    by_hand = hashlib.sha256(b"b\0" + b"1" * 64 + b"\0a\0" + b"2" * 64 + b"\0").hexdigest()
    assert entries_digest([("b", "1" * 64), ("a", "2" * 64)]) == by_hand
    assert entries_digest([("a", "2" * 64), ("b", "1" * 64)]) != by_hand  # the order is the caller's
    assert text_digest("x") == hashlib.sha256(b"x").hexdigest()


def test_files_are_named_by_their_path_below_the_root(tmp_path):
    (tmp_path / "d").mkdir()
    f, g = tmp_path / "d" / "f.txt", tmp_path / "g.txt"
    f.write_text("same")
    g.write_text("same")
    one = files_digest([f], tmp_path)
    assert one == entries_digest([("d/f.txt", file_digest(f))])
    assert one != files_digest([g], tmp_path)  # same bytes, another name


def test_a_listing_changes_with_its_names_not_their_contents():
    assert listing_digest(["b", "a"]) == listing_digest(["a", "b"]) == entries_digest([("a", ""), ("b", "")])
    assert listing_digest(["a"]) != listing_digest(["a", "b"])
