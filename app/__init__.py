"""probepath's REST service: bodies, MP sets and planning jobs over the planner library."""
