"""Progress of a long Brian2 run, shown with tqdm."""


def progress_report(bar, total):
    """A ``Network.run`` report callback that moves the tqdm ``bar`` to ``total`` (in
    the bar's units) as the run completes; one long run with this is cheaper than many
    short ones, each of which pays ``Network.run``'s preparation."""
    def report(elapsed, completed, start, duration):
        bar.update(completed * total - bar.n)
    return report
