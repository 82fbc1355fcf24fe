"""Plug-ins defined outside the vehdyn package, registered by tests (extension without edits)."""
