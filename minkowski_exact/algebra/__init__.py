"""Certified algebra: exact polynomials (FLINT), real algebraic numbers, polynomial systems.

This package knows nothing about curves.
"""
