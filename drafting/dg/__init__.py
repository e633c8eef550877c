"""Descriptive geometry on the sheet: Monge's plan and elevation, auxiliary views, traces and
piercing points, revolution and rabatment, plane sections, conics, surfaces, visibility, light
and shadow. Every operation drafts with the tools of :mod:`drafting.tools`.
"""
