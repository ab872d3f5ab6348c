"""The one error type of the package: bad input, reported to the user with exit status 2."""


class PlotInputError(Exception):
    """A run folder that cannot be plotted; the message names the file and what is wrong."""

    def __init__(self, source, problem):
        super().__init__(f"{source}: {problem}")
        self.source = str(source)
        self.problem = problem
