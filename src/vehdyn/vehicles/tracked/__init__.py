"""Tracked vehicles (kind "tracked"): a hull on road-wheel stations."""
