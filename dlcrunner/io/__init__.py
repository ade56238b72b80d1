"""File input and output: templates (TOML), campaign tables and time series (Parquet, and through
:mod:`dlcrunner.io.formats` CSV, OpenFAST .out/.outb and HAWC2 .sel/.dat). Only this package touches files."""
