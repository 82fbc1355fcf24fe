"""Seeing the motion: the scene of a run (body poses and drawing geometry), headless
animations (GIF, MP4), a self-contained three.js viewer (HTML) and glTF 2.0 export (GLB)."""
