"""The ``clothsep`` subcommands this package contributes.

Their parsers build without importing the parts (the handlers import them).
"""
