"""The guidelines' analysis: a batch's sessions reduced to rows (:mod:`.sweep`, which the batches
run) and the tables read from every batch's rows (:mod:`.tables`)."""
