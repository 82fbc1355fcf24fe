"""Wheeled vehicles (kind "car"): a body on axles assembled from suspension templates."""
