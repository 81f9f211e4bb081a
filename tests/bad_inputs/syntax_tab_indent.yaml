control:
	mode: manual
