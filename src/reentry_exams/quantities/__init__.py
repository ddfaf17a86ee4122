"""Quoted numbers, their intervals, interval arithmetic and the one unit vocabulary."""
