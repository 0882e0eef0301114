"""What the tests import: helpers, transcriptions of equations, case builders, reference makers."""
