"""A template file that is not UTF-8 TOML is one line naming the file and the byte, exit 2, no traceback."""

import pytest

from dlcrunner.errors import InputError
from dlcrunner.io.templates import read_template


def test_a_binary_template_is_refused_naming_the_byte(tmp_path):
    path = tmp_path / "turbine.toml"
    path.write_bytes(b"\xb4\x00\x10 random bytes")
    with pytest.raises(InputError, match=r"not UTF-8 text \(byte 0xb4 at offset 0\)"):
        read_template(path)


@pytest.mark.parametrize(
    ("make", "problem"),
    [
        (lambda p: p.mkdir(), "a directory, not a file"),
        (lambda p: p.symlink_to(p.name), "a symbolic link loop, not a file"),
        (lambda p: p.symlink_to("elsewhere.toml"), "a symbolic link to a missing file"),
        (lambda p: None, "not found"),
    ],
    ids=["directory", "link loop", "dangling link", "missing"],
)
def test_a_template_path_that_is_no_file_says_what_it_is(tmp_path, make, problem):
    """On main a directory and a link loop said 'template file not found'."""
    from dlcrunner.io.templates import load_turbine

    path = tmp_path / "turbine.toml"
    make(path)
    with pytest.raises(InputError) as caught:
        load_turbine(str(path))
    assert (caught.value.source, caught.value.message) == (str(path), f"template file: {problem}")


def test_a_directory_named_without_the_toml_suffix_is_a_directory_too(tmp_path):
    from dlcrunner.io.templates import load_turbine

    with pytest.raises(InputError) as caught:
        load_turbine(str(tmp_path))
    assert caught.value.message == "template file: a directory, not a file"


def test_arrays_nested_too_deeply_are_one_line_not_a_recursion_error(tmp_path):
    """On main tomllib's RecursionError reached the user as a traceback (third adversarial pass)."""
    path = tmp_path / "deep.toml"
    path.write_text("a = " + "[" * 100_000 + "]" * 100_000 + "\n")
    with pytest.raises(InputError) as caught:
        read_template(path)
    message = "arrays or tables nested too deeply to be a template"
    assert (caught.value.source, caught.value.message) == (str(path), message)
