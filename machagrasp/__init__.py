"""MachaGrasp: morphology-aware cross-embodiment grasp articulation."""

__version__ = "0.1.0"
