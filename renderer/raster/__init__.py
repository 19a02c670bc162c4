"""The raster pipeline: a frame plan drawn by GL passes into a render target, encoded as PNG."""
