"""Workflow support, the top layer: drawing discovery, the run lock and the stage scripts' entry point."""
