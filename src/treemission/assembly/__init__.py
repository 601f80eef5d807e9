"""The assembly record and readers of problem files."""
