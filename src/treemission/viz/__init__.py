"""Pictures of plans and verifications: figures, video and the report page."""
