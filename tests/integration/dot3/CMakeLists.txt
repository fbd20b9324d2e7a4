# dot3 cases end to end: each injected dot3 fault fails a dot3 case and nothing else.
