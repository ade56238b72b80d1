"""A template file that is not UTF-8 TOML is one line naming the file and the byte, exit 2, no traceback."""

import pytest

from dlcrunner.errors import InputError
from dlcrunner.io.templates import read_template


def test_a_binary_template_is_refused_naming_the_byte(tmp_path):
    path = tmp_path / "turbine.toml"
    path.write_bytes(b"\xb4\x00\x10 random bytes")
    with pytest.raises(InputError, match=r"not UTF-8 text \(byte 0xb4 at offset 0\)"):
        read_template(path)
