# Filled by the Setup A issue.
{}
