"""Reports: the one-page HTML report, pictures from standard views, the 3D view's scene."""

from planner.report.html import report_html
from planner.report.pictures import VIEWS, render
from planner.report.scene import scene_data

__all__ = ["VIEWS", "render", "report_html", "scene_data"]
