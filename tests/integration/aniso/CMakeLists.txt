# aniso cases end to end: each injected aniso fault fails a aniso case and nothing else.
