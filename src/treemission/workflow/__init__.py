"""The workflow: a problem built once and the stages over it."""
