# Filled in by the unit's author.
