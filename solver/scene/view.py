"""Moved to :mod:`solver.render.scene` (renderables live in solver/render/); kept for imports."""

from ..render.scene import TraceView, segment_json, trace_json

__all__ = ["TraceView", "segment_json", "trace_json"]
