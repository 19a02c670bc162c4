"""Many views of one request laid out: a sheet (PNG or SVG grid), an animation, a sprite strip."""
