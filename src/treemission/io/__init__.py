"""The only readers and writers of result files: the path file and a run folder's
manifest."""
