"""Plugins whose harm is done when their module is imported (SPEC §7 names them `MODULE:ATTR`).

Each module is one planted behaviour; only a plugin process may import them (the tests never do).
"""
