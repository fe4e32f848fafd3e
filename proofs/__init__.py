"""Machine certification of the paper's lemmas.

The lemmas of Theorem 5's argument (:mod:`.theorem5`) join the registry :data:`proofs.lemmas.LEMMAS` when the
package is imported — before any of its modules is used — so that certificates and ``prove`` name them too.
"""

from . import theorem5 as _theorem5  # noqa: F401  (registers t5_key, t5_tangent, t5_entry)
