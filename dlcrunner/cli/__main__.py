"""``python -m dlcrunner.cli``."""

from dlcrunner.cli import main

main()
