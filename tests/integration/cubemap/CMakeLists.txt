# cubemap cases end to end: each injected cubemap fault fails a cubemap case and nothing else.
