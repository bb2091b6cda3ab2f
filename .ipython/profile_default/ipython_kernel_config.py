# IPython settings for the kernels that execute the book (make execute, nbval, the site build;
# not make lab). A cell that is meant to fail shows the error itself, in one line, instead
# of a traceback through the library's internals with this machine's paths in it.
c = get_config()  # noqa: F821 -- provided by IPython when it loads this file
c.InteractiveShell.xmode = "Minimal"
