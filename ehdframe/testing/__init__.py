"""Reusable test helpers for ehdframe plugin authors (contract checks of pluggable parts)."""
