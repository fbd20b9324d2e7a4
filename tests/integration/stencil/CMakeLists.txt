# stencil cases end to end: each injected stencil fault fails a stencil case and nothing else.
