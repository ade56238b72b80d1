"""dlcrunner: design-load-case campaigns for wind turbines that support grid frequency."""

__version__ = "0.2.0"
